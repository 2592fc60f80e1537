# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 12_box_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/12_box.stl, mass: 0.267, xy: [0.457, 0.143], yaw: 3.823, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.541, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.295}
method: ellipsoid
