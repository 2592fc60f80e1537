# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 25_prism6_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/25_prism6.stl, mass: 0.076, xy: [0.49, -0.049], yaw: 0.303, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.713, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.367}
method: ellipsoid
