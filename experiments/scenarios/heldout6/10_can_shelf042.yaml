# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 10_can_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/10_can.stl, mass: 0.507, xy: [0.489, -0.119], yaw: 0.238, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.415, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.336}
method: ellipsoid
