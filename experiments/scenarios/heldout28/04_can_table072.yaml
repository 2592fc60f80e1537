# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 04_can_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/04_can.stl, mass: 0.143, xy: [0.503, 0.137], yaw: 0.926, max_regions: 1}
environment: {kind: table, height: 0.719, distance: 0.343}
method: ellipsoid
