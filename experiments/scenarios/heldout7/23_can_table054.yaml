# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 23_can_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/23_can.obj, mass: 0.314, xy: [0.548, -0.13], yaw: 5.995, max_regions: 1}
environment: {kind: table, height: 0.543, distance: 0.367}
method: ellipsoid
