# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 31_box_table065
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/31_box.stl, mass: 0.202, xy: [0.51, -0.138], yaw: 2.808, max_regions: 1}
environment: {kind: table, height: 0.653, distance: 0.334}
method: ellipsoid
