# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 04_prism4_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/04_prism4.obj, mass: 0.355, xy: [0.545, 0.063], yaw: 1.8, max_regions: 1}
environment: {kind: table, height: 0.693, distance: 0.289}
method: ellipsoid
