# Held out: judged on, never tuned on.
name: box_left_table080
robot: talos_hdh
object: {name: box, mass: 0.3, xy: [0.42, 0.12], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.8, distance: 0.3}
method: ellipsoid
