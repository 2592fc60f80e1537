# Held out: judged on, never tuned on.
name: hex_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/meshes/hex_prism.obj, mass: 0.15, xy: [0.52, -0.1], yaw: 0.5, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.6, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
