# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 02_prism8_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/02_prism8.obj, mass: 0.178, xy: [0.46, -0.128], yaw: 4.483, max_regions: 1}
environment: {kind: table, height: 0.798, distance: 0.379}
method: ellipsoid
