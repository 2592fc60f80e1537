# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 14_ellipsoid_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/14_ellipsoid.stl, mass: 0.087, xy: [0.429, -0.253], yaw: 1.966, max_regions: 1}
environment: {kind: table, height: 0.437, distance: 0.326}
method: ellipsoid
