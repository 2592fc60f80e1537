# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 11_ring_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/11_ring.stl, mass: 0.03, xy: [0.513, -0.104], yaw: 6.083, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.491, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.287}
method: ellipsoid
