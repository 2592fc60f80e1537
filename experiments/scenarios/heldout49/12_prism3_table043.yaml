# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 12_prism3_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/12_prism3.stl, mass: 0.054, xy: [0.522, 0.046], yaw: 0.993, max_regions: 1}
environment: {kind: table, height: 0.427, distance: 0.347}
method: ellipsoid
