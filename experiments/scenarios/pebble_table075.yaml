# A user mesh: a lumpy 73 mm stone of 0.15 kg, in mm (written by meshes/make_meshes.py).
name: pebble_table075
robot: talos_hdh
object: {name: experiments/scenarios/meshes/pebble.stl, mass: 0.15, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.75, distance: 0.3}
method: ellipsoid
