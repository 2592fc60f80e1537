# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 23_ring_shelf067
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/23_ring.stl, mass: 0.109, xy: [0.549, 0.029], yaw: 3.685, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.668, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.323}
method: ellipsoid
