# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 02_box_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/02_box.obj, mass: 0.533, xy: [0.475, -0.017], yaw: 4.515, max_regions: 1}
environment: {kind: table, height: 0.76, distance: 0.305}
method: ellipsoid
