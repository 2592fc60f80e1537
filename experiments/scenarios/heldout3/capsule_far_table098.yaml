# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: capsule_far_table098
robot: talos_hdh
object: {name: capsule, mass: 0.12, xy: [0.63, -0.06], yaw: 0.6, max_regions: 1}
environment: {kind: table, height: 0.98, distance: 0.34}
method: ellipsoid
