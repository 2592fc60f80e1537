# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 33_revolved_shelf109
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/33_revolved.stl, mass: 0.425, xy: [0.536, -0.029], yaw: 0.286, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.089, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.377}
method: ellipsoid
