# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 36_ring_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/36_ring.obj, mass: 0.102, xy: [0.5, -0.215], yaw: 0.369, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.107, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.292}
method: ellipsoid
