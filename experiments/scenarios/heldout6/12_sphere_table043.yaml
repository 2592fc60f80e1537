# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 12_sphere_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/12_sphere.stl, mass: 0.178, xy: [0.466, 0.046], yaw: 4.226, max_regions: 1}
environment: {kind: table, height: 0.428, distance: 0.285}
method: ellipsoid
