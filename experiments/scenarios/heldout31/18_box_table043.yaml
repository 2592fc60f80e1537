# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 18_box_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/18_box.stl, mass: 0.564, xy: [0.464, 0.057], yaw: 3.95, max_regions: 1}
environment: {kind: table, height: 0.431, distance: 0.294}
method: ellipsoid
