# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 04_sphere_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/04_sphere.obj, mass: 0.03, xy: [0.431, -0.068], yaw: 5.387, max_regions: 1}
environment: {kind: table, height: 0.962, distance: 0.35}
method: ellipsoid
