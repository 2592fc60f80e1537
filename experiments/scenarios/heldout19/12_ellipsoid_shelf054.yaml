# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 12_ellipsoid_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/12_ellipsoid.obj, mass: 0.101, xy: [0.513, -0.154], yaw: 3.721, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.539, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.294}
method: ellipsoid
