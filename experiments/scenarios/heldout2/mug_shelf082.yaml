# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: mug_shelf082
robot: talos_hdh
object: {name: mug, mass: 0.3, xy: [0.5, -0.16], yaw: 1.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.82, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
