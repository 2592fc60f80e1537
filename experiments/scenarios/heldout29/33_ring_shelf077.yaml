# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 33_ring_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/33_ring.stl, mass: 0.055, xy: [0.502, -0.138], yaw: 4.151, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.767, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.336}
method: ellipsoid
