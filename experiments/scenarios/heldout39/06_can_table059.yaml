# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 06_can_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/06_can.stl, mass: 0.68, xy: [0.517, -0.182], yaw: 4.731, max_regions: 1}
environment: {kind: table, height: 0.588, distance: 0.352}
method: ellipsoid
