# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 15_box_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/15_box.stl, mass: 0.104, xy: [0.489, -0.097], yaw: 1.612, max_regions: 1}
environment: {kind: table, height: 1.048, distance: 0.327}
method: ellipsoid
