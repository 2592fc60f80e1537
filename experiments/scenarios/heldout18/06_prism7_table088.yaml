# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 06_prism7_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/06_prism7.obj, mass: 0.673, xy: [0.483, -0.053], yaw: 4.56, max_regions: 1}
environment: {kind: table, height: 0.879, distance: 0.364}
method: ellipsoid
