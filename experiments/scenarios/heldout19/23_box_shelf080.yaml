# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 23_box_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/23_box.obj, mass: 0.166, xy: [0.478, -0.103], yaw: 3.001, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.798, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.343}
method: ellipsoid
