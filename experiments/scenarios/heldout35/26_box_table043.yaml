# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 26_box_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/26_box.stl, mass: 0.751, xy: [0.484, -0.027], yaw: 3.652, max_regions: 1}
environment: {kind: table, height: 0.434, distance: 0.305}
method: ellipsoid
