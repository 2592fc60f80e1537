# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 30_prism6_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/30_prism6.stl, mass: 0.087, xy: [0.491, 0.09], yaw: 1.653, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.929, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.339}
method: ellipsoid
