# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 22_sphere_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/22_sphere.obj, mass: 0.098, xy: [0.476, -0.185], yaw: 0.151, max_regions: 1}
environment: {kind: table, height: 0.582, distance: 0.365}
method: ellipsoid
