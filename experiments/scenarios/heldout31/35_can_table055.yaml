# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 35_can_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/35_can.stl, mass: 0.322, xy: [0.542, -0.284], yaw: 4.826, max_regions: 1}
environment: {kind: table, height: 0.551, distance: 0.292}
method: ellipsoid
