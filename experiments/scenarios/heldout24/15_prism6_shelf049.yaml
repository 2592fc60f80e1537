# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 15_prism6_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/15_prism6.stl, mass: 0.367, xy: [0.482, -0.093], yaw: 1.695, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.486, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.354}
method: ellipsoid
