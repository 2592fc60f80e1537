# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 19_prism7_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/19_prism7.obj, mass: 0.518, xy: [0.496, 0.039], yaw: 4.905, max_regions: 1}
environment: {kind: table, height: 0.49, distance: 0.361}
method: ellipsoid
