# A can to the robot's left (the right hand reaches across).
name: can_left
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.45, 0.15], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.75, distance: 0.3}
method: ellipsoid
