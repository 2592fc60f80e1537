# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 31_capsule_lying_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/31_capsule_lying.stl, mass: 0.431, xy: [0.512, -0.149], yaw: 3.987, max_regions: 1}
environment: {kind: table, height: 1.046, distance: 0.287}
method: ellipsoid
