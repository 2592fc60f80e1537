# Held out: judged on, never tuned on.
name: cube_table045
robot: talos_hdh
object: {name: cube, mass: null, xy: [0.45, -0.22], yaw: 0.3, max_regions: 1}
environment: {kind: table, height: 0.45, distance: 0.3}
method: ellipsoid
