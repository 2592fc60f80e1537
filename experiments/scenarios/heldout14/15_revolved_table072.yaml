# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 15_revolved_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/15_revolved.stl, mass: 0.413, xy: [0.542, -0.246], yaw: 5.837, max_regions: 3}
environment: {kind: table, height: 0.717, distance: 0.329}
method: ellipsoid
