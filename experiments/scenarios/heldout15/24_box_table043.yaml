# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 24_box_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/24_box.stl, mass: 0.579, xy: [0.547, 0.125], yaw: 0.638, max_regions: 1}
environment: {kind: table, height: 0.43, distance: 0.318}
method: ellipsoid
