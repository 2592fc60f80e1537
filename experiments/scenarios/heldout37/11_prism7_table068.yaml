# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 11_prism7_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/11_prism7.stl, mass: 0.569, xy: [0.519, -0.197], yaw: 4.185, max_regions: 1}
environment: {kind: table, height: 0.677, distance: 0.293}
method: ellipsoid
