# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 20_prism7_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/20_prism7.stl, mass: 0.091, xy: [0.492, -0.156], yaw: 2.886, max_regions: 1}
environment: {kind: table, height: 0.474, distance: 0.37}
method: ellipsoid
