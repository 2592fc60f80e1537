# A can on a 0.5 m table.
name: can_table050
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.5, distance: 0.3}
method: ellipsoid
