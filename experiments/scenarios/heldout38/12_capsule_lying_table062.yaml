# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 12_capsule_lying_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/12_capsule_lying.stl, mass: 0.234, xy: [0.457, 0.113], yaw: 5.669, max_regions: 1}
environment: {kind: table, height: 0.623, distance: 0.288}
method: ellipsoid
