# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 15_box_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/15_box.stl, mass: 0.471, xy: [0.449, 0.028], yaw: 0.091, max_regions: 1}
environment: {kind: table, height: 0.552, distance: 0.286}
method: ellipsoid
