# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 26_box_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/26_box.obj, mass: 0.266, xy: [0.528, -0.144], yaw: 3.255, max_regions: 1}
environment: {kind: table, height: 0.893, distance: 0.351}
method: ellipsoid
