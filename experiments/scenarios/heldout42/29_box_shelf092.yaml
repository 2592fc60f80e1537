# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 29_box_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/29_box.stl, mass: 0.126, xy: [0.448, -0.039], yaw: 5.687, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.923, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.32}
method: ellipsoid
