# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 00_prism7_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/00_prism7.stl, mass: 0.387, xy: [0.55, -0.006], yaw: 1.473, max_regions: 1}
environment: {kind: table, height: 0.432, distance: 0.285}
method: ellipsoid
