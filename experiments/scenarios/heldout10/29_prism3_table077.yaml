# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 29_prism3_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/29_prism3.obj, mass: 0.176, xy: [0.533, -0.013], yaw: 1.928, max_regions: 1}
environment: {kind: table, height: 0.767, distance: 0.364}
method: ellipsoid
