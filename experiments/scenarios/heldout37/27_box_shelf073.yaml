# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 27_box_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/27_box.obj, mass: 0.703, xy: [0.512, -0.003], yaw: 1.819, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.728, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.329}
method: ellipsoid
