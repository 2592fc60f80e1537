# A can on a 1.1 m bar table.
name: can_table110
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 1.1, distance: 0.3}
method: ellipsoid
