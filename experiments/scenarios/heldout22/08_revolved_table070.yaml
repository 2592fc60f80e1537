# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 08_revolved_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/08_revolved.obj, mass: 0.12, xy: [0.542, -0.081], yaw: 0.703, max_regions: 3}
environment: {kind: table, height: 0.704, distance: 0.288}
method: ellipsoid
