# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 23_prism6_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/23_prism6.stl, mass: 0.105, xy: [0.549, -0.169], yaw: 2.4, max_regions: 1}
environment: {kind: table, height: 0.807, distance: 0.341}
method: ellipsoid
