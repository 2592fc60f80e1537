# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 00_can_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/00_can.stl, mass: 0.348, xy: [0.427, 0.038], yaw: 4.982, max_regions: 1}
environment: {kind: table, height: 1, distance: 0.331}
method: ellipsoid
