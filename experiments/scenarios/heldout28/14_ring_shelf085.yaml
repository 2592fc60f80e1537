# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 14_ring_shelf085
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/14_ring.stl, mass: 0.084, xy: [0.402, -0.007], yaw: 2.271, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.846, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.292}
method: ellipsoid
