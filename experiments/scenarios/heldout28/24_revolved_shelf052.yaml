# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 24_revolved_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/24_revolved.stl, mass: 0.496, xy: [0.541, -0.151], yaw: 1.844, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.518, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.332}
method: ellipsoid
