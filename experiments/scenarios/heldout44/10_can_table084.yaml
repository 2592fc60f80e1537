# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 10_can_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/10_can.stl, mass: 0.274, xy: [0.464, -0.292], yaw: 5.028, max_regions: 1}
environment: {kind: table, height: 0.842, distance: 0.288}
method: ellipsoid
