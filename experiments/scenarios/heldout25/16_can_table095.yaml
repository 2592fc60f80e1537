# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 16_can_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/16_can.stl, mass: 0.181, xy: [0.482, 0.107], yaw: 3.364, max_regions: 1}
environment: {kind: table, height: 0.947, distance: 0.34}
method: ellipsoid
