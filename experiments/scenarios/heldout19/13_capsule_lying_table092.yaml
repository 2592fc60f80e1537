# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 13_capsule_lying_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/13_capsule_lying.stl, mass: 0.289, xy: [0.547, -0.032], yaw: 2.359, max_regions: 1}
environment: {kind: table, height: 0.916, distance: 0.34}
method: ellipsoid
