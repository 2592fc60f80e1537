# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 37_prism5_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/37_prism5.stl, mass: 0.03, xy: [0.479, -0.092], yaw: 3.494, max_regions: 1}
environment: {kind: table, height: 0.424, distance: 0.366}
method: ellipsoid
