# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 00_can_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/00_can.obj, mass: 0.233, xy: [0.489, -0.187], yaw: 4.047, max_regions: 1}
environment: {kind: table, height: 0.477, distance: 0.32}
method: ellipsoid
