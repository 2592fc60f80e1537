# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 24_prism4_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/24_prism4.stl, mass: 0.043, xy: [0.44, -0.226], yaw: 4.588, max_regions: 1}
environment: {kind: table, height: 1.049, distance: 0.304}
method: ellipsoid
