# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 32_can_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/32_can.stl, mass: 0.592, xy: [0.497, -0.267], yaw: 1.518, max_regions: 1}
environment: {kind: table, height: 0.748, distance: 0.318}
method: ellipsoid
