# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 15_can_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/15_can.stl, mass: 0.451, xy: [0.477, 0.076], yaw: 4.77, max_regions: 1}
environment: {kind: table, height: 0.713, distance: 0.35}
method: ellipsoid
