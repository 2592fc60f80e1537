# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: capsule_shelf052
robot: talos_hdh
object: {name: capsule, mass: null, xy: [0.5, -0.2], yaw: 1.4, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.52, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
