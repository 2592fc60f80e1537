# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 17_prism6_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/17_prism6.obj, mass: 0.557, xy: [0.461, 0.014], yaw: 1.587, max_regions: 1}
environment: {kind: table, height: 0.415, distance: 0.375}
method: ellipsoid
