# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 18_ring_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/18_ring.stl, mass: 0.044, xy: [0.483, -0.122], yaw: 1.268, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.555, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.308}
method: ellipsoid
