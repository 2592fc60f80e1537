# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 06_ring_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/06_ring.stl, mass: 0.03, xy: [0.499, -0.214], yaw: 2.207, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.403, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.315}
method: ellipsoid
