# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 01_box_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/01_box.obj, mass: 0.361, xy: [0.463, 0.052], yaw: 3.888, max_regions: 1}
environment: {kind: table, height: 0.518, distance: 0.325}
method: ellipsoid
