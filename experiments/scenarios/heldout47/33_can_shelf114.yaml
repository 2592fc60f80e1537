# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 33_can_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/33_can.stl, mass: 0.108, xy: [0.513, -0.103], yaw: 1.351, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.142, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.372}
method: ellipsoid
