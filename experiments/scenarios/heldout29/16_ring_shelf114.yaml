# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 16_ring_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/16_ring.stl, mass: 0.03, xy: [0.492, -0.134], yaw: 0.411, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.135, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.375}
method: ellipsoid
