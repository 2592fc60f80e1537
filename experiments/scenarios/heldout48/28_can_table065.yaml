# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 28_can_table065
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/28_can.stl, mass: 0.274, xy: [0.471, 0.045], yaw: 4.861, max_regions: 1}
environment: {kind: table, height: 0.652, distance: 0.354}
method: ellipsoid
