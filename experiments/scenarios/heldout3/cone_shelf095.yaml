# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: cone_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/cone.obj, mass: 0.08, xy: [0.5, -0.14], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, distance: 0.35, depth: 0.45, width: 0.6, shelf_height: 0.95, clearance: 0.3}
method: ellipsoid
