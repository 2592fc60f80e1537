# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 23_box_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/23_box.stl, mass: 0.44, xy: [0.49, -0.064], yaw: 3.263, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.743, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.331}
method: ellipsoid
