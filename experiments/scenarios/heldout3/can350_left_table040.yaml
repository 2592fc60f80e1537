# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: can350_left_table040
robot: talos_hdh
object: {name: can_350ml, mass: 0.6, xy: [0.4, 0.18], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.4, distance: 0.3}
method: ellipsoid
