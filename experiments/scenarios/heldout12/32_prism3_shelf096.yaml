# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 32_prism3_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/32_prism3.stl, mass: 0.18, xy: [0.424, -0.078], yaw: 1.921, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.965, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.296}
method: ellipsoid
