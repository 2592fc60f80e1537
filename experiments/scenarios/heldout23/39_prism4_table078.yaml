# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 39_prism4_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/39_prism4.stl, mass: 0.262, xy: [0.471, -0.025], yaw: 1.77, max_regions: 1}
environment: {kind: table, height: 0.785, distance: 0.325}
method: ellipsoid
