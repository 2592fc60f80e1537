# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 08_box_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/08_box.stl, mass: 0.03, xy: [0.499, -0.171], yaw: 1.926, max_regions: 1}
environment: {kind: table, height: 0.969, distance: 0.335}
method: ellipsoid
