# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 02_capsule_lying_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/02_capsule_lying.stl, mass: 0.051, xy: [0.428, -0.145], yaw: 0.226, max_regions: 1}
environment: {kind: table, height: 0.692, distance: 0.29}
method: ellipsoid
