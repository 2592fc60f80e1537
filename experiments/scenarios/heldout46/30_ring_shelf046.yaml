# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 30_ring_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/30_ring.stl, mass: 0.051, xy: [0.455, -0.026], yaw: 5.078, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.465, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.346}
method: ellipsoid
