# A drink carton turned 40 degrees.
name: juice_yaw
robot: talos_hdh
object: {name: juice_box, mass: null, xy: [0.45, -0.25], yaw: 0.7, max_regions: 1}
environment: {kind: table, height: 0.75, distance: 0.3}
method: ellipsoid
