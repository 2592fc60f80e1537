# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 01_box_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/01_box.obj, mass: 0.151, xy: [0.522, -0.052], yaw: 0.482, max_regions: 1}
environment: {kind: table, height: 0.726, distance: 0.374}
method: ellipsoid
