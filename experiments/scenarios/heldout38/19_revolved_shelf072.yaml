# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 19_revolved_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/19_revolved.obj, mass: 0.524, xy: [0.469, -0.182], yaw: 4.046, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.718, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.307}
method: ellipsoid
