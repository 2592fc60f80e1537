# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 31_revolved_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/31_revolved.obj, mass: 0.34, xy: [0.484, -0.156], yaw: 3.306, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.014, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.33}
method: ellipsoid
