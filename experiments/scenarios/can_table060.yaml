# A heavy can (envelope only) on a 0.6 m table.
name: can_table060
robot: talos_hdh
object: {name: can_350ml, mass: 0.35, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.6, distance: 0.3}
method: ellipsoid
