# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 20_box_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/20_box.stl, mass: 0.13, xy: [0.491, 0.066], yaw: 1.797, max_regions: 1}
environment: {kind: table, height: 0.463, distance: 0.338}
method: ellipsoid
