# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 14_capsule_lying_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/14_capsule_lying.stl, mass: 0.153, xy: [0.445, -0.016], yaw: 5.304, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.057, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.296}
method: ellipsoid
