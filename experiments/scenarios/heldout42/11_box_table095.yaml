# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 11_box_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/11_box.obj, mass: 0.175, xy: [0.531, -0.272], yaw: 0.008, max_regions: 1}
environment: {kind: table, height: 0.947, distance: 0.292}
method: ellipsoid
