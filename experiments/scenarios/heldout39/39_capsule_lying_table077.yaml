# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 39_capsule_lying_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/39_capsule_lying.stl, mass: 0.131, xy: [0.516, -0.031], yaw: 3.22, max_regions: 1}
environment: {kind: table, height: 0.769, distance: 0.338}
method: ellipsoid
