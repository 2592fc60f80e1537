# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 07_box_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/07_box.stl, mass: 0.191, xy: [0.451, 0.011], yaw: 5.154, max_regions: 1}
environment: {kind: table, height: 1.005, distance: 0.309}
method: ellipsoid
