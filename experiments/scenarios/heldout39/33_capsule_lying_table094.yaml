# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 33_capsule_lying_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/33_capsule_lying.stl, mass: 0.388, xy: [0.488, -0.153], yaw: 2.996, max_regions: 1}
environment: {kind: table, height: 0.937, distance: 0.323}
method: ellipsoid
