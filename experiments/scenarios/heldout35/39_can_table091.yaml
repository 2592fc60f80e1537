# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 39_can_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/39_can.stl, mass: 0.201, xy: [0.496, -0.275], yaw: 3.087, max_regions: 1}
environment: {kind: table, height: 0.911, distance: 0.281}
method: ellipsoid
