# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 06_prism4_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/06_prism4.stl, mass: 0.132, xy: [0.529, -0.17], yaw: 0.425, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.955, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.303}
method: ellipsoid
