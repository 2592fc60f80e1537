# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 13_sphere_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/13_sphere.stl, mass: 0.123, xy: [0.421, -0.166], yaw: 0.077, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.695, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.343}
method: ellipsoid
