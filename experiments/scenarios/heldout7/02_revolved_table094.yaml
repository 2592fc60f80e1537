# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 02_revolved_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/02_revolved.stl, mass: 0.088, xy: [0.53, -0.164], yaw: 0.324, max_regions: 3}
environment: {kind: table, height: 0.943, distance: 0.35}
method: ellipsoid
