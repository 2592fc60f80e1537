# A cube on a 1.2 m fridge shelf.
name: cube_shelf120
robot: talos_hdh
object: {name: cube, mass: null, xy: [0.5, -0.12], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.2, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
