# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 15_can_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/15_can.obj, mass: 0.498, xy: [0.453, -0.271], yaw: 0.469, max_regions: 1}
environment: {kind: table, height: 0.734, distance: 0.331}
method: ellipsoid
