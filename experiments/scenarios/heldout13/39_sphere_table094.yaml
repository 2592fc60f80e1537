# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 39_sphere_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/39_sphere.stl, mass: 0.147, xy: [0.443, -0.034], yaw: 5.968, max_regions: 1}
environment: {kind: table, height: 0.936, distance: 0.303}
method: ellipsoid
