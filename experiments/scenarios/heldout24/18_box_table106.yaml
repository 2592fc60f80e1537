# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 18_box_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/18_box.stl, mass: 0.107, xy: [0.539, -0.217], yaw: 1.749, max_regions: 1}
environment: {kind: table, height: 1.06, distance: 0.3}
method: ellipsoid
