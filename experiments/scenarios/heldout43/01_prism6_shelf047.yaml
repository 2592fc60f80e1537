# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 01_prism6_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/01_prism6.obj, mass: 0.698, xy: [0.431, -0.15], yaw: 2.023, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.474, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.312}
method: ellipsoid
