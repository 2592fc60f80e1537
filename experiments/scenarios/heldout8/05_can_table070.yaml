# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 05_can_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/05_can.stl, mass: 0.224, xy: [0.485, -0.071], yaw: 3.742, max_regions: 1}
environment: {kind: table, height: 0.696, distance: 0.305}
method: ellipsoid
