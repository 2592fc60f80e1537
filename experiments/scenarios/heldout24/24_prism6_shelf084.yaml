# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 24_prism6_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/24_prism6.obj, mass: 0.161, xy: [0.472, -0.228], yaw: 5.995, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.841, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.343}
method: ellipsoid
