# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 04_sphere_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/04_sphere.stl, mass: 0.141, xy: [0.412, -0.261], yaw: 3.014, max_regions: 1}
environment: {kind: table, height: 0.632, distance: 0.327}
method: ellipsoid
