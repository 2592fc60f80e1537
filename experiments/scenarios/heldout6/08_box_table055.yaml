# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 08_box_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/08_box.obj, mass: 0.195, xy: [0.51, -0.118], yaw: 1.553, max_regions: 1}
environment: {kind: table, height: 0.551, distance: 0.328}
method: ellipsoid
