# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 11_ring_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/11_ring.obj, mass: 0.112, xy: [0.515, 0.06], yaw: 1.71, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.542, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.371}
method: ellipsoid
