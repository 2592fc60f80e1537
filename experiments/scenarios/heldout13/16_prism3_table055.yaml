# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 16_prism3_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/16_prism3.stl, mass: 0.136, xy: [0.424, 0.041], yaw: 4.657, max_regions: 1}
environment: {kind: table, height: 0.552, distance: 0.303}
method: ellipsoid
