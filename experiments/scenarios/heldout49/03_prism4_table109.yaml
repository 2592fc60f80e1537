# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 03_prism4_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/03_prism4.stl, mass: 0.053, xy: [0.485, 0.038], yaw: 1.557, max_regions: 1}
environment: {kind: table, height: 1.088, distance: 0.307}
method: ellipsoid
