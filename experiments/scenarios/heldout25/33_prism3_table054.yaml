# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 33_prism3_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/33_prism3.stl, mass: 0.083, xy: [0.54, -0.261], yaw: 4.696, max_regions: 1}
environment: {kind: table, height: 0.544, distance: 0.312}
method: ellipsoid
