# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 27_box_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/27_box.stl, mass: 0.344, xy: [0.436, -0.201], yaw: 5.82, max_regions: 1}
environment: {kind: table, height: 0.66, distance: 0.289}
method: ellipsoid
