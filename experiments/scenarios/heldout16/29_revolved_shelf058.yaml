# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 29_revolved_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/29_revolved.obj, mass: 0.548, xy: [0.47, -0.168], yaw: 5.533, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.584, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.361}
method: ellipsoid
