# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 22_prism6_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/22_prism6.obj, mass: 0.393, xy: [0.419, 0.021], yaw: 2.905, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.922, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.287}
method: ellipsoid
