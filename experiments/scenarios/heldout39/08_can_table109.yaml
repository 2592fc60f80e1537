# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 08_can_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/08_can.stl, mass: 0.422, xy: [0.447, 0.096], yaw: 2.869, max_regions: 1}
environment: {kind: table, height: 1.093, distance: 0.36}
method: ellipsoid
