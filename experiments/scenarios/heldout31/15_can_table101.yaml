# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 15_can_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/15_can.stl, mass: 0.755, xy: [0.455, -0.289], yaw: 5.889, max_regions: 1}
environment: {kind: table, height: 1.008, distance: 0.349}
method: ellipsoid
