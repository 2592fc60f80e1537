# Held out: judged on, never tuned on.
name: can_far_table070
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.65, -0.3], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.7, distance: 0.3}
method: ellipsoid
