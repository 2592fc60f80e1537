# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 08_can_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/08_can.stl, mass: 0.174, xy: [0.539, -0.003], yaw: 5.514, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.748, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.369}
method: ellipsoid
