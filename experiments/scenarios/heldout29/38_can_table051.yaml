# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 38_can_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/38_can.obj, mass: 0.196, xy: [0.511, 0.09], yaw: 5.396, max_regions: 1}
environment: {kind: table, height: 0.506, distance: 0.303}
method: ellipsoid
