# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 19_can_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/19_can.stl, mass: 0.479, xy: [0.54, 0.093], yaw: 3.46, max_regions: 1}
environment: {kind: table, height: 0.485, distance: 0.329}
method: ellipsoid
