# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 05_ring_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/05_ring.stl, mass: 0.135, xy: [0.452, 0.076], yaw: 2.696, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.883, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.358}
method: ellipsoid
