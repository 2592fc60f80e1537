# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 27_capsule_lying_shelf067
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/27_capsule_lying.stl, mass: 0.334, xy: [0.542, -0.023], yaw: 3.871, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.674, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.318}
method: ellipsoid
