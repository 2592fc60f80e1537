# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 20_capsule_lying_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/20_capsule_lying.stl, mass: 0.284, xy: [0.469, 0.064], yaw: 3.695, max_regions: 1}
environment: {kind: table, height: 0.503, distance: 0.318}
method: ellipsoid
