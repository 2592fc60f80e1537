# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 21_capsule_lying_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/21_capsule_lying.stl, mass: 0.558, xy: [0.487, 0.069], yaw: 2.368, max_regions: 1}
environment: {kind: table, height: 0.512, distance: 0.322}
method: ellipsoid
