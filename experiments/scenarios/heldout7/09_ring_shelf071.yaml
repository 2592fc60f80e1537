# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 09_ring_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/09_ring.stl, mass: 0.067, xy: [0.507, 0.026], yaw: 4.938, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.712, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.359}
method: ellipsoid
