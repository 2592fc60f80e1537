# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 28_capsule_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/28_capsule.stl, mass: 0.471, xy: [0.503, -0.125], yaw: 0.588, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.915, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.297}
method: ellipsoid
