# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 07_box_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/07_box.stl, mass: 0.172, xy: [0.453, 0.147], yaw: 1.081, max_regions: 1}
environment: {kind: table, height: 1.026, distance: 0.298}
method: ellipsoid
