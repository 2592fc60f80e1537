# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 37_prism3_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/37_prism3.stl, mass: 0.037, xy: [0.506, -0.219], yaw: 2.213, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.702, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.331}
method: ellipsoid
