# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 35_prism8_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/35_prism8.obj, mass: 0.214, xy: [0.537, -0.138], yaw: 2.793, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.684, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.326}
method: ellipsoid
