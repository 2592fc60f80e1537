# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 37_prism5_shelf069
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/37_prism5.stl, mass: 0.085, xy: [0.459, 0.142], yaw: 2.524, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.688, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.294}
method: ellipsoid
