# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 36_prism5_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/36_prism5.obj, mass: 0.216, xy: [0.471, -0.18], yaw: 5.438, max_regions: 1}
environment: {kind: table, height: 0.802, distance: 0.358}
method: ellipsoid
