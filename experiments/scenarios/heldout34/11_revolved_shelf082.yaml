# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 11_revolved_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/11_revolved.stl, mass: 0.88, xy: [0.519, -0.047], yaw: 2.545, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.823, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.309}
method: ellipsoid
