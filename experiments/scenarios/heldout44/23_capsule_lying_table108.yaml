# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 23_capsule_lying_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/23_capsule_lying.stl, mass: 0.146, xy: [0.519, -0.112], yaw: 5.869, max_regions: 1}
environment: {kind: table, height: 1.077, distance: 0.338}
method: ellipsoid
