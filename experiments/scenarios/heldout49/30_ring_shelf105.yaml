# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 30_ring_shelf105
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/30_ring.stl, mass: 0.03, xy: [0.529, -0.052], yaw: 0.046, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.049, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.33}
method: ellipsoid
