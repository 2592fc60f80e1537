# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 19_capsule_lying_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/19_capsule_lying.obj, mass: 0.222, xy: [0.479, 0.073], yaw: 0.556, max_regions: 1}
environment: {kind: table, height: 0.773, distance: 0.328}
method: ellipsoid
