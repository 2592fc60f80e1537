# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 31_ring_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/31_ring.stl, mass: 0.081, xy: [0.411, 0.068], yaw: 1.383, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.881, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.316}
method: ellipsoid
