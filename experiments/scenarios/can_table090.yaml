# A can on a 0.9 m counter.
name: can_table090
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.9, distance: 0.3}
method: ellipsoid
