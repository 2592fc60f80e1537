# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 20_revolved_shelf109
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/20_revolved.stl, mass: 0.094, xy: [0.487, -0.053], yaw: 2.347, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.086, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.356}
method: ellipsoid
