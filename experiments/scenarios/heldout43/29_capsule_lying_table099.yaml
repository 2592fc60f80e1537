# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 29_capsule_lying_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/29_capsule_lying.stl, mass: 0.308, xy: [0.474, 0.049], yaw: 1.116, max_regions: 1}
environment: {kind: table, height: 0.986, distance: 0.309}
method: ellipsoid
