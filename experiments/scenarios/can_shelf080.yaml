# A can on a 0.8 m fridge shelf.
name: can_shelf080
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.5, -0.12], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.8, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
