# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 34_box_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/34_box.stl, mass: 0.664, xy: [0.446, 0.031], yaw: 5.812, max_regions: 1}
environment: {kind: table, height: 1.062, distance: 0.316}
method: ellipsoid
