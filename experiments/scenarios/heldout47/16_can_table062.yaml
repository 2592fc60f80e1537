# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 16_can_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/16_can.stl, mass: 0.11, xy: [0.529, 0.13], yaw: 2.736, max_regions: 1}
environment: {kind: table, height: 0.617, distance: 0.314}
method: ellipsoid
