# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 15_can_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/15_can.stl, mass: 0.46, xy: [0.522, 0.016], yaw: 2.535, max_regions: 1}
environment: {kind: table, height: 0.591, distance: 0.338}
method: ellipsoid
