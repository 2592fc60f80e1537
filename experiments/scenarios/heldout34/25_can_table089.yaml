# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 25_can_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/25_can.stl, mass: 0.527, xy: [0.477, 0.096], yaw: 5.426, max_regions: 1}
environment: {kind: table, height: 0.887, distance: 0.351}
method: ellipsoid
