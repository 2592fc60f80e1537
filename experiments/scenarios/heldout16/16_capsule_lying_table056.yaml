# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 16_capsule_lying_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/16_capsule_lying.stl, mass: 0.112, xy: [0.455, 0.093], yaw: 0.953, max_regions: 1}
environment: {kind: table, height: 0.562, distance: 0.294}
method: ellipsoid
