# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 08_ring_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/08_ring.obj, mass: 0.03, xy: [0.504, -0.038], yaw: 4.94, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.486, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.336}
method: ellipsoid
