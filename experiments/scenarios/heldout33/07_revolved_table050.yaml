# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 07_revolved_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/07_revolved.stl, mass: 0.455, xy: [0.469, -0.07], yaw: 4.38, max_regions: 3}
environment: {kind: table, height: 0.505, distance: 0.343}
method: ellipsoid
