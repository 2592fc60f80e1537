# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 13_ring_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/13_ring.obj, mass: 0.03, xy: [0.415, -0.16], yaw: 0.192, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.471, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.315}
method: ellipsoid
