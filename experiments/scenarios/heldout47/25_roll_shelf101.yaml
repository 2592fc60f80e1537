# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 25_roll_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/25_roll.stl, mass: 0.317, xy: [0.446, -0.003], yaw: 2.276, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.008, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.329}
method: ellipsoid
