# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 02_prism7_shelf107
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/02_prism7.stl, mass: 0.083, xy: [0.518, -0.03], yaw: 6.275, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.068, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.325}
method: ellipsoid
