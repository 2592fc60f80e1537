# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: slab_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/slab.obj, mass: 0.45, xy: [0.52, -0.12], yaw: 0.2, max_regions: 1}
environment: {kind: fridge, distance: 0.35, depth: 0.45, width: 0.6, shelf_height: 0.65, clearance: 0.32}
method: ellipsoid
