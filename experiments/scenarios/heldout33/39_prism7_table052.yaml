# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 39_prism7_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/39_prism7.stl, mass: 0.161, xy: [0.498, -0.234], yaw: 4.971, max_regions: 1}
environment: {kind: table, height: 0.521, distance: 0.336}
method: ellipsoid
