# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 15_prism5_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/15_prism5.stl, mass: 0.339, xy: [0.505, -0.214], yaw: 2.798, max_regions: 1}
environment: {kind: table, height: 0.769, distance: 0.294}
method: ellipsoid
