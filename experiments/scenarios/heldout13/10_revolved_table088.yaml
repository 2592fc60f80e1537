# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 10_revolved_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/10_revolved.stl, mass: 0.282, xy: [0.477, -0.047], yaw: 5.241, max_regions: 3}
environment: {kind: table, height: 0.882, distance: 0.315}
method: ellipsoid
