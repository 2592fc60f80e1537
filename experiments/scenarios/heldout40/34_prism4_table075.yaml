# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 34_prism4_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/34_prism4.obj, mass: 0.437, xy: [0.409, 0.033], yaw: 1.568, max_regions: 1}
environment: {kind: table, height: 0.752, distance: 0.31}
method: ellipsoid
