# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 05_capsule_lying_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/05_capsule_lying.stl, mass: 0.416, xy: [0.509, -0.241], yaw: 4.822, max_regions: 1}
environment: {kind: table, height: 0.657, distance: 0.315}
method: ellipsoid
