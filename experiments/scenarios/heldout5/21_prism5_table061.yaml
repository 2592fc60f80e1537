# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 21_prism5_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/21_prism5.stl, mass: 0.312, xy: [0.537, -0.066], yaw: 3.713, max_regions: 1}
environment: {kind: table, height: 0.608, distance: 0.359}
method: ellipsoid
