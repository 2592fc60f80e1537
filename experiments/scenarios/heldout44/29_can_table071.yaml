# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 29_can_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/29_can.obj, mass: 0.652, xy: [0.441, 0.136], yaw: 5.992, max_regions: 1}
environment: {kind: table, height: 0.713, distance: 0.358}
method: ellipsoid
