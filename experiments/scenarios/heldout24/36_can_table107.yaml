# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 36_can_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/36_can.stl, mass: 0.236, xy: [0.492, -0.236], yaw: 6.127, max_regions: 1}
environment: {kind: table, height: 1.071, distance: 0.378}
method: ellipsoid
