# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 39_can_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/39_can.stl, mass: 0.141, xy: [0.453, -0.146], yaw: 2.232, max_regions: 1}
environment: {kind: table, height: 0.908, distance: 0.359}
method: ellipsoid
