# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 09_can_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/09_can.stl, mass: 0.364, xy: [0.453, 0.02], yaw: 3.307, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.015, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.297}
method: ellipsoid
