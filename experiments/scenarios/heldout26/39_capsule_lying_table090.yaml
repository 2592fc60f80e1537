# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 39_capsule_lying_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/39_capsule_lying.stl, mass: 0.384, xy: [0.503, 0.018], yaw: 3.415, max_regions: 1}
environment: {kind: table, height: 0.897, distance: 0.337}
method: ellipsoid
