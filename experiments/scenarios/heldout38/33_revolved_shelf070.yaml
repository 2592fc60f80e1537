# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 33_revolved_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/33_revolved.stl, mass: 0.611, xy: [0.471, 0.016], yaw: 2.576, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.7, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.335}
method: ellipsoid
