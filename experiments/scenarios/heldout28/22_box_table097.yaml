# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 22_box_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/22_box.stl, mass: 0.032, xy: [0.446, 0.092], yaw: 0.304, max_regions: 1}
environment: {kind: table, height: 0.966, distance: 0.356}
method: ellipsoid
