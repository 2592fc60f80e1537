# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 35_can_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/35_can.stl, mass: 0.44, xy: [0.455, -0.13], yaw: 0.651, max_regions: 1}
environment: {kind: table, height: 0.786, distance: 0.37}
method: ellipsoid
