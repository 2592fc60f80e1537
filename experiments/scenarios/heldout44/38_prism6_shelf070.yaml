# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 38_prism6_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/38_prism6.stl, mass: 0.598, xy: [0.52, -0.067], yaw: 5.535, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.704, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.289}
method: ellipsoid
