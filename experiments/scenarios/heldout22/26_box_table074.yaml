# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 26_box_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/26_box.obj, mass: 0.255, xy: [0.47, -0.277], yaw: 1.685, max_regions: 1}
environment: {kind: table, height: 0.737, distance: 0.284}
method: ellipsoid
