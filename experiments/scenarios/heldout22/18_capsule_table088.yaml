# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 18_capsule_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/18_capsule.obj, mass: 0.541, xy: [0.519, -0.07], yaw: 0.491, max_regions: 1}
environment: {kind: table, height: 0.882, distance: 0.353}
method: ellipsoid
