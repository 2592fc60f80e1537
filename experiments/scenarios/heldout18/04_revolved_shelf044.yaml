# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 04_revolved_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/04_revolved.obj, mass: 0.248, xy: [0.509, 0.118], yaw: 1.323, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.443, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.303}
method: ellipsoid
