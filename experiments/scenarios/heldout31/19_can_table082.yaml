# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 19_can_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/19_can.stl, mass: 0.267, xy: [0.45, -0.295], yaw: 4.01, max_regions: 1}
environment: {kind: table, height: 0.817, distance: 0.289}
method: ellipsoid
