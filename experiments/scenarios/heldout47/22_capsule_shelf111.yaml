# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 22_capsule_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/22_capsule.stl, mass: 0.098, xy: [0.499, -0.124], yaw: 6.121, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.11, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.339}
method: ellipsoid
