# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 25_prism4_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/25_prism4.stl, mass: 0.064, xy: [0.446, -0.029], yaw: 4.552, max_regions: 1}
environment: {kind: table, height: 0.811, distance: 0.281}
method: ellipsoid
