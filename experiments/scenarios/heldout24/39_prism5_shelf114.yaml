# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 39_prism5_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/39_prism5.stl, mass: 0.327, xy: [0.549, -0.008], yaw: 2.29, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.136, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.294}
method: ellipsoid
