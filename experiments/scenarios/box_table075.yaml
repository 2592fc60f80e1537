# A 0.3 kg box at waist height.
name: box_table075
robot: talos_hdh
object: {name: box, mass: 0.3, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.75, distance: 0.3}
method: ellipsoid
