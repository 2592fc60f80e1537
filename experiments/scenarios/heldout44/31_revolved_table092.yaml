# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 31_revolved_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/31_revolved.obj, mass: 0.108, xy: [0.525, -0.025], yaw: 0.729, max_regions: 3}
environment: {kind: table, height: 0.924, distance: 0.364}
method: ellipsoid
