# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 37_can_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/37_can.obj, mass: 0.098, xy: [0.434, -0.016], yaw: 6.269, max_regions: 1}
environment: {kind: table, height: 0.999, distance: 0.372}
method: ellipsoid
