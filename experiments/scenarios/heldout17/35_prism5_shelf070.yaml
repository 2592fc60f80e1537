# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 35_prism5_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/35_prism5.obj, mass: 0.393, xy: [0.422, -0.003], yaw: 1.721, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.7, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.315}
method: ellipsoid
