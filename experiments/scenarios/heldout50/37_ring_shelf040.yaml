# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 37_ring_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/37_ring.stl, mass: 0.166, xy: [0.493, -0.201], yaw: 2.337, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.401, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.334}
method: ellipsoid
