# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 23_can_shelf089
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/23_can.stl, mass: 0.165, xy: [0.509, 0.094], yaw: 5.482, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.894, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.359}
method: ellipsoid
