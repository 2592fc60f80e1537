# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 31_capsule_lying_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/31_capsule_lying.stl, mass: 0.283, xy: [0.528, 0.088], yaw: 4.194, max_regions: 1}
environment: {kind: table, height: 0.767, distance: 0.31}
method: ellipsoid
