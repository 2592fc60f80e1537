# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 38_can_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/38_can.obj, mass: 0.524, xy: [0.441, -0.033], yaw: 1.303, max_regions: 1}
environment: {kind: table, height: 0.962, distance: 0.293}
method: ellipsoid
