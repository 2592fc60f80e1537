# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 29_capsule_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/29_capsule.stl, mass: 0.297, xy: [0.529, 0.053], yaw: 3.421, max_regions: 1}
environment: {kind: table, height: 1.032, distance: 0.288}
method: ellipsoid
