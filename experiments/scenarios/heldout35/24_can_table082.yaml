# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 24_can_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/24_can.stl, mass: 0.813, xy: [0.547, -0.007], yaw: 2.849, max_regions: 1}
environment: {kind: table, height: 0.82, distance: 0.336}
method: ellipsoid
