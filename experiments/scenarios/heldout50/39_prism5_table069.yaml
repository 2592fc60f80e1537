# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 39_prism5_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/39_prism5.stl, mass: 0.213, xy: [0.501, -0.198], yaw: 2.569, max_regions: 1}
environment: {kind: table, height: 0.688, distance: 0.348}
method: ellipsoid
