# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 12_box_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/12_box.obj, mass: 0.347, xy: [0.513, -0.141], yaw: 2.233, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.492, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.31}
method: ellipsoid
