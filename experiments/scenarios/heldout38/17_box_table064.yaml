# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 17_box_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/17_box.stl, mass: 0.581, xy: [0.541, -0.074], yaw: 2.513, max_regions: 1}
environment: {kind: table, height: 0.637, distance: 0.336}
method: ellipsoid
