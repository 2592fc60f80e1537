# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 23_ring_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/23_ring.obj, mass: 0.03, xy: [0.541, -0.02], yaw: 4.86, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.764, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.365}
method: ellipsoid
