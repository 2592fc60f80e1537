# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 22_capsule_lying_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/22_capsule_lying.obj, mass: 0.469, xy: [0.491, -0.237], yaw: 1.889, max_regions: 1}
environment: {kind: table, height: 1.037, distance: 0.303}
method: ellipsoid
