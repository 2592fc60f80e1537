# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 16_revolved_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/16_revolved.stl, mass: 0.288, xy: [0.486, -0.214], yaw: 4.535, max_regions: 3}
environment: {kind: table, height: 0.732, distance: 0.354}
method: ellipsoid
