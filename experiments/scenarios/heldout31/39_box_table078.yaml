# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 39_box_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/39_box.stl, mass: 0.147, xy: [0.532, 0.112], yaw: 2.245, max_regions: 1}
environment: {kind: table, height: 0.784, distance: 0.336}
method: ellipsoid
