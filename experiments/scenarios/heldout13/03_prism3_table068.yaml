# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 03_prism3_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/03_prism3.stl, mass: 0.438, xy: [0.457, 0.025], yaw: 6.267, max_regions: 1}
environment: {kind: table, height: 0.676, distance: 0.34}
method: ellipsoid
