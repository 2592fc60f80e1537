# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 07_capsule_lying_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/07_capsule_lying.stl, mass: 0.462, xy: [0.549, -0.062], yaw: 4.499, max_regions: 1}
environment: {kind: table, height: 0.72, distance: 0.335}
method: ellipsoid
