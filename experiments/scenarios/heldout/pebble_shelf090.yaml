# Held out: judged on, never tuned on.
name: pebble_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/meshes/pebble.stl, mass: 0.3, xy: [0.5, -0.1], yaw: 1.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.9, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
