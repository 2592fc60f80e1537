# Held out: judged on, never tuned on.
name: capsule_shelf100
robot: talos_hdh
object: {name: capsule, mass: null, xy: [0.5, -0.1], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.0, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
