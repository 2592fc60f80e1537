# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 35_prism5_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/35_prism5.stl, mass: 0.086, xy: [0.539, 0.09], yaw: 2.039, max_regions: 1}
environment: {kind: table, height: 0.516, distance: 0.287}
method: ellipsoid
