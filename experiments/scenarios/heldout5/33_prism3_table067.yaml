# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 33_prism3_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/33_prism3.obj, mass: 0.196, xy: [0.542, 0.113], yaw: 0.508, max_regions: 1}
environment: {kind: table, height: 0.667, distance: 0.369}
method: ellipsoid
