# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 31_sphere_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/31_sphere.stl, mass: 0.414, xy: [0.41, -0.172], yaw: 4.992, max_regions: 1}
environment: {kind: table, height: 0.721, distance: 0.319}
method: ellipsoid
