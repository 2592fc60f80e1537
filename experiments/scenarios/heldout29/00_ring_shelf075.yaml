# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 00_ring_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/00_ring.stl, mass: 0.09, xy: [0.541, -0.166], yaw: 5.857, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.746, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.287}
method: ellipsoid
