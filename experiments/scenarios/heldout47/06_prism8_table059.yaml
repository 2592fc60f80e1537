# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 06_prism8_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/06_prism8.obj, mass: 0.205, xy: [0.507, 0.112], yaw: 4.406, max_regions: 1}
environment: {kind: table, height: 0.589, distance: 0.314}
method: ellipsoid
