# Held out: judged on, never tuned on.
name: cube_yaw_table100
robot: talos_hdh
object: {name: cube, mass: null, xy: [0.45, -0.25], yaw: 1.2, max_regions: 1}
environment: {kind: table, height: 1.0, distance: 0.3}
method: ellipsoid
