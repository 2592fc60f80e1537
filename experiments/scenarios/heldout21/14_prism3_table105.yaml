# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 14_prism3_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/14_prism3.stl, mass: 0.258, xy: [0.533, -0.288], yaw: 0.793, max_regions: 1}
environment: {kind: table, height: 1.048, distance: 0.354}
method: ellipsoid
