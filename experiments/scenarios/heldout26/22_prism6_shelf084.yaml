# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 22_prism6_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/22_prism6.obj, mass: 0.225, xy: [0.443, -0.214], yaw: 5.647, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.845, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.34}
method: ellipsoid
