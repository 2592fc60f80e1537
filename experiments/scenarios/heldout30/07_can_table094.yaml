# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 07_can_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/07_can.stl, mass: 0.288, xy: [0.51, -0.117], yaw: 0.565, max_regions: 1}
environment: {kind: table, height: 0.935, distance: 0.35}
method: ellipsoid
