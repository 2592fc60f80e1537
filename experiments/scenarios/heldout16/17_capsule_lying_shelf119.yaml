# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 17_capsule_lying_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/17_capsule_lying.stl, mass: 0.338, xy: [0.503, 0.149], yaw: 0.396, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.191, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.327}
method: ellipsoid
