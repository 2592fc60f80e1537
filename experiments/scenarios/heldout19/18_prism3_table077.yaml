# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 18_prism3_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/18_prism3.stl, mass: 0.063, xy: [0.506, -0.212], yaw: 0.681, max_regions: 1}
environment: {kind: table, height: 0.774, distance: 0.38}
method: ellipsoid
