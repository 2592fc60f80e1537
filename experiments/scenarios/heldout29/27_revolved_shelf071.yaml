# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 27_revolved_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/27_revolved.stl, mass: 0.291, xy: [0.462, -0.073], yaw: 3.385, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.707, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.359}
method: ellipsoid
