# A capsule on a 0.7 m table.
name: capsule_table070
robot: talos_hdh
object: {name: capsule, mass: null, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.7, distance: 0.3}
method: ellipsoid
