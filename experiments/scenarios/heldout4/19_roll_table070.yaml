# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 19_roll_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/19_roll.stl, mass: 0.04, xy: [0.539, -0.062], yaw: 4.626, max_regions: 1}
environment: {kind: table, height: 0.696, distance: 0.34}
method: ellipsoid
