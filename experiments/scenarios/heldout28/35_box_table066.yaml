# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 35_box_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/35_box.stl, mass: 0.278, xy: [0.499, -0.08], yaw: 5.602, max_regions: 1}
environment: {kind: table, height: 0.665, distance: 0.329}
method: ellipsoid
