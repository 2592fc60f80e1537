# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 24_box_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/24_box.obj, mass: 0.337, xy: [0.543, -0.199], yaw: 2.273, max_regions: 1}
environment: {kind: table, height: 0.995, distance: 0.367}
method: ellipsoid
