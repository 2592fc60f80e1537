# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 32_box_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/32_box.obj, mass: 0.294, xy: [0.461, -0.191], yaw: 1.292, max_regions: 1}
environment: {kind: table, height: 0.691, distance: 0.339}
method: ellipsoid
