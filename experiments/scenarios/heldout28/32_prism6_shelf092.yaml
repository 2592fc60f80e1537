# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 32_prism6_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/32_prism6.obj, mass: 0.497, xy: [0.531, 0.051], yaw: 1.628, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.925, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.289}
method: ellipsoid
