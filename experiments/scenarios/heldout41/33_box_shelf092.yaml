# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 33_box_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/33_box.stl, mass: 0.207, xy: [0.448, -0.117], yaw: 4.061, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.915, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.355}
method: ellipsoid
