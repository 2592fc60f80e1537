# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: juice_shelf118
robot: talos_hdh
object: {name: juice_box, mass: null, xy: [0.5, -0.18], yaw: -0.8, max_regions: 1}
environment: {kind: fridge, distance: 0.35, depth: 0.45, width: 0.6, shelf_height: 1.18, clearance: 0.28}
method: ellipsoid
