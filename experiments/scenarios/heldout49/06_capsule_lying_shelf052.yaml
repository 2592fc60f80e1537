# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 06_capsule_lying_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/06_capsule_lying.stl, mass: 0.387, xy: [0.522, 0.142], yaw: 1.466, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.524, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.297}
method: ellipsoid
