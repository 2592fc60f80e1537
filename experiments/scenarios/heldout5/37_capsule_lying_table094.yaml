# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 37_capsule_lying_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/37_capsule_lying.stl, mass: 0.189, xy: [0.519, -0.105], yaw: 4.33, max_regions: 1}
environment: {kind: table, height: 0.945, distance: 0.358}
method: ellipsoid
