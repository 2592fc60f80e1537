# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 26_ring_shelf059
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/26_ring.obj, mass: 0.04, xy: [0.491, 0.076], yaw: 3.762, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.586, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.292}
method: ellipsoid
