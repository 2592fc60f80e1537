# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 39_prism6_shelf091
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/39_prism6.obj, mass: 0.155, xy: [0.451, 0.147], yaw: 2.587, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.906, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.353}
method: ellipsoid
