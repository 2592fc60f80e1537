# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 13_prism4_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/13_prism4.stl, mass: 0.452, xy: [0.446, -0.192], yaw: 2.804, max_regions: 1}
environment: {kind: table, height: 0.877, distance: 0.323}
method: ellipsoid
