# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: juice_left_table068
robot: talos_hdh
object: {name: juice_box, mass: null, xy: [0.44, 0.06], yaw: 2.2, max_regions: 1}
environment: {kind: table, height: 0.68, distance: 0.3}
method: ellipsoid
