# Held out: judged on, never tuned on.
name: bottle_table065
robot: talos_hdh
object: {name: pet_bottle, mass: 0.5, xy: [0.45, -0.24], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.65, distance: 0.3}
method: ellipsoid
