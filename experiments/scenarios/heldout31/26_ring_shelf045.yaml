# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 26_ring_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/26_ring.stl, mass: 0.03, xy: [0.438, -0.17], yaw: 4.356, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.451, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.307}
method: ellipsoid
