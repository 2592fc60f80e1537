# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 28_capsule_lying_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/28_capsule_lying.stl, mass: 0.447, xy: [0.548, -0.157], yaw: 5.207, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.555, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.343}
method: ellipsoid
