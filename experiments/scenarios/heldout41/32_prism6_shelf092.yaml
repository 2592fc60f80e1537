# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 32_prism6_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/32_prism6.obj, mass: 0.107, xy: [0.524, 0.086], yaw: 3.564, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.915, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.346}
method: ellipsoid
