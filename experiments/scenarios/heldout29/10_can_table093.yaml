# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 10_can_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/10_can.obj, mass: 0.255, xy: [0.499, -0.212], yaw: 3.1, max_regions: 1}
environment: {kind: table, height: 0.932, distance: 0.343}
method: ellipsoid
