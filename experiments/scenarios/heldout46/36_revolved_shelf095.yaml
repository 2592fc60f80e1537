# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 36_revolved_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/36_revolved.obj, mass: 0.389, xy: [0.533, -0.13], yaw: 4.343, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.952, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.285}
method: ellipsoid
