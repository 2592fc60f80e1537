# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 10_box_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/10_box.obj, mass: 0.22, xy: [0.547, -0.227], yaw: 2.762, max_regions: 1}
environment: {kind: table, height: 0.692, distance: 0.374}
method: ellipsoid
