# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 16_prism8_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/16_prism8.stl, mass: 0.243, xy: [0.488, 0.028], yaw: 4.75, max_regions: 1}
environment: {kind: table, height: 0.545, distance: 0.339}
method: ellipsoid
