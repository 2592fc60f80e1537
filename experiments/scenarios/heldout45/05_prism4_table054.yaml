# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 05_prism4_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/05_prism4.obj, mass: 0.491, xy: [0.526, 0.148], yaw: 2.198, max_regions: 1}
environment: {kind: table, height: 0.541, distance: 0.338}
method: ellipsoid
