# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 39_box_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/39_box.stl, mass: 0.171, xy: [0.535, -0.053], yaw: 0.557, max_regions: 1}
environment: {kind: table, height: 0.409, distance: 0.283}
method: ellipsoid
