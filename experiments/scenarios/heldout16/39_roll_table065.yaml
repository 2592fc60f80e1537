# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 39_roll_table065
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/39_roll.stl, mass: 0.033, xy: [0.534, -0.287], yaw: 1.519, max_regions: 1}
environment: {kind: table, height: 0.647, distance: 0.333}
method: ellipsoid
