# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 28_capsule_lying_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/28_capsule_lying.stl, mass: 0.405, xy: [0.517, -0.16], yaw: 3.491, max_regions: 1}
environment: {kind: table, height: 0.473, distance: 0.305}
method: ellipsoid
