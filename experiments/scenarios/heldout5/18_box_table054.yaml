# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 18_box_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/18_box.stl, mass: 0.218, xy: [0.515, 0.09], yaw: 5.184, max_regions: 1}
environment: {kind: table, height: 0.536, distance: 0.318}
method: ellipsoid
