# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: bottle_table092
robot: talos_hdh
object: {name: pet_bottle, mass: 0.5, xy: [0.47, -0.06], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.92, distance: 0.3}
method: ellipsoid
