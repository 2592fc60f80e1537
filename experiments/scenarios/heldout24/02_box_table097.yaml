# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 02_box_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/02_box.stl, mass: 0.249, xy: [0.509, -0.224], yaw: 2.176, max_regions: 1}
environment: {kind: table, height: 0.968, distance: 0.304}
method: ellipsoid
