# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 30_revolved_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/30_revolved.stl, mass: 0.422, xy: [0.444, -0.141], yaw: 1.55, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.925, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.332}
method: ellipsoid
