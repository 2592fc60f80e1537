# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 17_capsule_lying_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/17_capsule_lying.stl, mass: 0.064, xy: [0.461, -0.233], yaw: 2.261, max_regions: 1}
environment: {kind: table, height: 0.582, distance: 0.333}
method: ellipsoid
