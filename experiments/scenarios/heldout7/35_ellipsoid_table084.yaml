# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 35_ellipsoid_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/35_ellipsoid.obj, mass: 0.179, xy: [0.511, -0.06], yaw: 3, max_regions: 1}
environment: {kind: table, height: 0.838, distance: 0.31}
method: ellipsoid
