# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 01_can_shelf105
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/01_can.obj, mass: 0.709, xy: [0.471, -0.09], yaw: 0.108, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.05, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.304}
method: ellipsoid
