# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 09_roll_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/09_roll.stl, mass: 0.143, xy: [0.524, -0.119], yaw: 0.465, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.965, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.285}
method: ellipsoid
