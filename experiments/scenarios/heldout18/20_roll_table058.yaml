# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 20_roll_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/20_roll.stl, mass: 0.098, xy: [0.462, 0.06], yaw: 0.822, max_regions: 1}
environment: {kind: table, height: 0.58, distance: 0.352}
method: ellipsoid
