# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 19_box_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/19_box.stl, mass: 0.179, xy: [0.53, 0.095], yaw: 6.1, max_regions: 1}
environment: {kind: table, height: 0.41, distance: 0.329}
method: ellipsoid
