# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 30_prism6_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/30_prism6.stl, mass: 0.387, xy: [0.545, -0.258], yaw: 2.15, max_regions: 1}
environment: {kind: table, height: 0.537, distance: 0.283}
method: ellipsoid
