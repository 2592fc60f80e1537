# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 38_ring_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/38_ring.obj, mass: 0.064, xy: [0.492, -0.044], yaw: 1.215, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.511, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.346}
method: ellipsoid
