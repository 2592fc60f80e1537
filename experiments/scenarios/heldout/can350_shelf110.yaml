# Held out: judged on, never tuned on.
name: can350_shelf110
robot: talos_hdh
object: {name: can_350ml, mass: 0.35, xy: [0.5, -0.14], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.1, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
