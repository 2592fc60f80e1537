# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 17_prism3_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/17_prism3.stl, mass: 0.03, xy: [0.435, 0.076], yaw: 2.151, max_regions: 1}
environment: {kind: table, height: 0.509, distance: 0.32}
method: ellipsoid
