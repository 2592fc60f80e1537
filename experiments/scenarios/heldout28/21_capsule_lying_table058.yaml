# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 21_capsule_lying_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/21_capsule_lying.stl, mass: 0.143, xy: [0.503, -0.167], yaw: 0.284, max_regions: 1}
environment: {kind: table, height: 0.584, distance: 0.292}
method: ellipsoid
