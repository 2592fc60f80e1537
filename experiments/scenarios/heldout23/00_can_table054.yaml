# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 00_can_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/00_can.stl, mass: 0.189, xy: [0.542, -0.118], yaw: 1.142, max_regions: 1}
environment: {kind: table, height: 0.539, distance: 0.309}
method: ellipsoid
