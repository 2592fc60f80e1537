# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 03_revolved_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/03_revolved.obj, mass: 0.351, xy: [0.447, -0.122], yaw: 0.508, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.858, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.355}
method: ellipsoid
