# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 17_prism4_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/17_prism4.stl, mass: 0.119, xy: [0.417, 0.043], yaw: 0.005, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.714, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.328}
method: ellipsoid
