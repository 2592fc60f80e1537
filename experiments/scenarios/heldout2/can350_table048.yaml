# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: can350_table048
robot: talos_hdh
object: {name: can_350ml, mass: 0.37, xy: [0.52, -0.3], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.48, distance: 0.32}
method: ellipsoid
