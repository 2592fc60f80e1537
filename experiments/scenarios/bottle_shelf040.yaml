# A PET bottle on a 0.4 m fridge shelf.
name: bottle_shelf040
robot: talos_hdh
object: {name: pet_bottle, mass: 0.5, xy: [0.55, -0.12], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.4, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
