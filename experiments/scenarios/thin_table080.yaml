# A marker-thin rod (24 mm) standing on a 0.8 m table.
name: thin_table080
robot: talos_hdh
object: {name: thin_cylinder, mass: null, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.8, distance: 0.3}
method: ellipsoid
