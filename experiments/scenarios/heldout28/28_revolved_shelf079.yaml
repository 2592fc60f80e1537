# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 28_revolved_shelf079
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/28_revolved.stl, mass: 0.404, xy: [0.547, 0.119], yaw: 5.636, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.791, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.327}
method: ellipsoid
