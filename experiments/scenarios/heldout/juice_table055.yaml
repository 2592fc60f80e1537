# Held out: judged on, never tuned on.
name: juice_table055
robot: talos_hdh
object: {name: juice_box, mass: null, xy: [0.47, -0.2], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.55, distance: 0.3}
method: ellipsoid
