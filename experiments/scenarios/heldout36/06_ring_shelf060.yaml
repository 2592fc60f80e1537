# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 06_ring_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/06_ring.stl, mass: 0.073, xy: [0.541, -0.09], yaw: 3.881, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.604, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.343}
method: ellipsoid
