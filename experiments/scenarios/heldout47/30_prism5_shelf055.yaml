# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 30_prism5_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/30_prism5.stl, mass: 0.189, xy: [0.482, -0.172], yaw: 6.005, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.553, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.315}
method: ellipsoid
