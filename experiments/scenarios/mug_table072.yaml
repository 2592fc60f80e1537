# A mug (handle towards the robot's side) on a 0.72 m table.
name: mug_table072
robot: talos_hdh
object: {name: mug, mass: 0.3, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.72, distance: 0.3}
method: ellipsoid
