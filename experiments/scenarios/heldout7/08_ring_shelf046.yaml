# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 08_ring_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/08_ring.obj, mass: 0.03, xy: [0.506, 0.08], yaw: 0.346, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.463, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.369}
method: ellipsoid
