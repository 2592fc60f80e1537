# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 09_capsule_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/09_capsule.stl, mass: 0.265, xy: [0.448, -0.085], yaw: 1.657, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.782, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.343}
method: ellipsoid
