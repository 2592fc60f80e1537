# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 03_ellipsoid_table110
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/03_ellipsoid.stl, mass: 0.212, xy: [0.463, -0.073], yaw: 0.335, max_regions: 1}
environment: {kind: table, height: 1.097, distance: 0.297}
method: ellipsoid
