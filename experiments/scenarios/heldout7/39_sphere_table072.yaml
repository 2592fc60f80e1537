# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 39_sphere_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/39_sphere.stl, mass: 0.116, xy: [0.428, 0.133], yaw: 5.275, max_regions: 1}
environment: {kind: table, height: 0.72, distance: 0.324}
method: ellipsoid
