# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 23_ring_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/23_ring.obj, mass: 0.046, xy: [0.466, -0.129], yaw: 2.261, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.543, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.304}
method: ellipsoid
