# Held out: judged on, never tuned on.
name: thin_table105
robot: talos_hdh
object: {name: thin_cylinder, mass: null, xy: [0.43, -0.27], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 1.05, distance: 0.3}
method: ellipsoid
