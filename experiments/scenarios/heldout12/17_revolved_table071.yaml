# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 17_revolved_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/17_revolved.stl, mass: 0.293, xy: [0.539, -0.292], yaw: 0.513, max_regions: 3}
environment: {kind: table, height: 0.713, distance: 0.329}
method: ellipsoid
