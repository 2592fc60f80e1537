# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 08_can_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/08_can.stl, mass: 0.73, xy: [0.448, 0.002], yaw: 0.973, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.713, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.312}
method: ellipsoid
