# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 36_capsule_lying_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/36_capsule_lying.stl, mass: 0.142, xy: [0.465, 0.073], yaw: 3.105, max_regions: 1}
environment: {kind: table, height: 0.789, distance: 0.343}
method: ellipsoid
