# Held out: judged on, never tuned on.
name: mug_table095
robot: talos_hdh
object: {name: mug, mass: 0.3, xy: [0.42, -0.28], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.95, distance: 0.3}
method: ellipsoid
