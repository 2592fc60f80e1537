# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 29_prism7_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/29_prism7.obj, mass: 0.146, xy: [0.456, -0.025], yaw: 4.737, max_regions: 1}
environment: {kind: table, height: 0.712, distance: 0.326}
method: ellipsoid
