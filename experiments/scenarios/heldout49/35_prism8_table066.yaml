# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 35_prism8_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/35_prism8.obj, mass: 0.375, xy: [0.438, 0.143], yaw: 5.822, max_regions: 1}
environment: {kind: table, height: 0.657, distance: 0.344}
method: ellipsoid
