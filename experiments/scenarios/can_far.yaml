# A can 0.4 m behind the table's edge.
name: can_far
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.7, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.75, distance: 0.3}
method: ellipsoid
