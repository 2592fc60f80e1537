# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 30_capsule_lying_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/30_capsule_lying.obj, mass: 0.205, xy: [0.541, 0.029], yaw: 5.825, max_regions: 1}
environment: {kind: table, height: 0.915, distance: 0.371}
method: ellipsoid
