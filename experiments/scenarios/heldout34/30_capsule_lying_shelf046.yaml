# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 30_capsule_lying_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/30_capsule_lying.stl, mass: 0.261, xy: [0.49, -0.035], yaw: 5.509, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.459, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.297}
method: ellipsoid
