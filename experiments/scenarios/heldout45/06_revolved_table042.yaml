# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 06_revolved_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/06_revolved.stl, mass: 0.271, xy: [0.525, 0.053], yaw: 3.478, max_regions: 3}
environment: {kind: table, height: 0.424, distance: 0.375}
method: ellipsoid
