# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 12_ring_shelf105
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/12_ring.stl, mass: 0.078, xy: [0.499, -0.161], yaw: 5.326, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.053, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.302}
method: ellipsoid
