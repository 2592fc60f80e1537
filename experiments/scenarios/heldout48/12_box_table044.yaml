# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 12_box_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/12_box.obj, mass: 0.215, xy: [0.522, 0.107], yaw: 5.789, max_regions: 1}
environment: {kind: table, height: 0.445, distance: 0.347}
method: ellipsoid
