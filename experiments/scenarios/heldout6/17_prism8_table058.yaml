# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 17_prism8_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/17_prism8.obj, mass: 0.073, xy: [0.537, 0.082], yaw: 5.316, max_regions: 1}
environment: {kind: table, height: 0.581, distance: 0.288}
method: ellipsoid
