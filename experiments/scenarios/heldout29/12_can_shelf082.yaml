# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 12_can_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/12_can.stl, mass: 0.238, xy: [0.512, -0.14], yaw: 0.947, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.821, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.365}
method: ellipsoid
