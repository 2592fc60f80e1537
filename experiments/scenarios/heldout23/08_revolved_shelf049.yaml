# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 08_revolved_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/08_revolved.stl, mass: 0.497, xy: [0.446, 0.054], yaw: 6.089, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.491, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.325}
method: ellipsoid
