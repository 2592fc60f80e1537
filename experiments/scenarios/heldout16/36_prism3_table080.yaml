# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 36_prism3_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/36_prism3.stl, mass: 0.056, xy: [0.441, -0.246], yaw: 5.236, max_regions: 1}
environment: {kind: table, height: 0.799, distance: 0.32}
method: ellipsoid
