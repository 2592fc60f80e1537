# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 34_revolved_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/34_revolved.stl, mass: 1.126, xy: [0.522, -0.196], yaw: 3.978, max_regions: 3}
environment: {kind: table, height: 0.551, distance: 0.292}
method: ellipsoid
