# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 30_ellipsoid_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/30_ellipsoid.stl, mass: 0.354, xy: [0.528, 0.008], yaw: 0.138, max_regions: 1}
environment: {kind: table, height: 0.711, distance: 0.292}
method: ellipsoid
