# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 14_box_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/14_box.stl, mass: 0.236, xy: [0.491, -0.223], yaw: 1.138, max_regions: 1}
environment: {kind: table, height: 0.843, distance: 0.344}
method: ellipsoid
