# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: thin_far_table078
robot: talos_hdh
object: {name: thin_cylinder, mass: null, xy: [0.6, -0.32], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.78, distance: 0.32}
method: ellipsoid
