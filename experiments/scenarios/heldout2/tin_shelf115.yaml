# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: tin_shelf115
robot: talos_hdh
object: {name: experiments/scenarios/heldout2/meshes/tin.obj, mass: 0.18, xy: [0.5, -0.15], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.15, distance: 0.35, clearance: 0.28, depth: 0.45, width: 0.6}
method: ellipsoid
