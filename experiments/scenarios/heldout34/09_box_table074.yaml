# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 09_box_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/09_box.stl, mass: 0.525, xy: [0.458, -0.139], yaw: 3.639, max_regions: 1}
environment: {kind: table, height: 0.737, distance: 0.326}
method: ellipsoid
