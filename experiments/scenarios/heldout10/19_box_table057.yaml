# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 19_box_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/19_box.stl, mass: 0.548, xy: [0.533, -0.22], yaw: 0.66, max_regions: 1}
environment: {kind: table, height: 0.571, distance: 0.334}
method: ellipsoid
