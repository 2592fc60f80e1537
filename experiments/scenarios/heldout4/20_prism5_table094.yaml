# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 20_prism5_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/20_prism5.stl, mass: 0.14, xy: [0.466, -0.096], yaw: 3.045, max_regions: 1}
environment: {kind: table, height: 0.94, distance: 0.324}
method: ellipsoid
