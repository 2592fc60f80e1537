# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 20_can_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/20_can.obj, mass: 0.142, xy: [0.532, -0.046], yaw: 6.067, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.512, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.38}
method: ellipsoid
