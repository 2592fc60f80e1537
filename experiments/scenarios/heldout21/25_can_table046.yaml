# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 25_can_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/25_can.stl, mass: 0.511, xy: [0.458, -0.054], yaw: 6.179, max_regions: 1}
environment: {kind: table, height: 0.465, distance: 0.332}
method: ellipsoid
