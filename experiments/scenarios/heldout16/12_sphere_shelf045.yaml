# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 12_sphere_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/12_sphere.obj, mass: 0.03, xy: [0.542, 0.147], yaw: 4.266, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.452, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.327}
method: ellipsoid
