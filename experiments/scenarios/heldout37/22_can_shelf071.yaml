# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 22_can_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/22_can.stl, mass: 0.463, xy: [0.537, -0.166], yaw: 1.7, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.714, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.352}
method: ellipsoid
