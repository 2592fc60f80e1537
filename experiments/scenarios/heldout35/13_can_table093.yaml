# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 13_can_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/13_can.stl, mass: 0.247, xy: [0.457, -0.214], yaw: 5.55, max_regions: 1}
environment: {kind: table, height: 0.93, distance: 0.291}
method: ellipsoid
