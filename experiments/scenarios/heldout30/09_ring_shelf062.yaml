# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 09_ring_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/09_ring.obj, mass: 0.148, xy: [0.539, -0.042], yaw: 1.117, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.623, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.324}
method: ellipsoid
