# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 26_can_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/26_can.obj, mass: 0.914, xy: [0.424, 0.067], yaw: 0.327, max_regions: 1}
environment: {kind: table, height: 0.659, distance: 0.293}
method: ellipsoid
