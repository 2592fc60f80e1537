# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 28_revolved_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/28_revolved.obj, mass: 0.398, xy: [0.486, 0.004], yaw: 3.736, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.043, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.377}
method: ellipsoid
