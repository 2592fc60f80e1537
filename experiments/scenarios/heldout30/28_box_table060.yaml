# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 28_box_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/28_box.stl, mass: 0.615, xy: [0.491, -0.006], yaw: 1.488, max_regions: 1}
environment: {kind: table, height: 0.604, distance: 0.375}
method: ellipsoid
