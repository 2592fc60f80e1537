# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 09_can_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/09_can.stl, mass: 0.252, xy: [0.541, 0.141], yaw: 1.49, max_regions: 1}
environment: {kind: table, height: 0.833, distance: 0.281}
method: ellipsoid
