# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 06_ellipsoid_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/06_ellipsoid.obj, mass: 0.117, xy: [0.454, 0.01], yaw: 2.495, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.142, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.324}
method: ellipsoid
