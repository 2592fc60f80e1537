# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 26_sphere_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/26_sphere.obj, mass: 0.09, xy: [0.513, -0.116], yaw: 0.154, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.697, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.373}
method: ellipsoid
