# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 26_prism6_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/26_prism6.obj, mass: 0.077, xy: [0.402, -0.176], yaw: 4.147, max_regions: 1}
environment: {kind: table, height: 0.428, distance: 0.316}
method: ellipsoid
