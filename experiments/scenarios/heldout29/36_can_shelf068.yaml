# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 36_can_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/36_can.stl, mass: 0.289, xy: [0.446, -0.041], yaw: 3.082, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.685, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.294}
method: ellipsoid
