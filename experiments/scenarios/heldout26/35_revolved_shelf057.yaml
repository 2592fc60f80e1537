# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 35_revolved_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/35_revolved.stl, mass: 0.453, xy: [0.539, -0.183], yaw: 1.719, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.57, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.341}
method: ellipsoid
