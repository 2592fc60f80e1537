# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 35_capsule_lying_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/35_capsule_lying.stl, mass: 0.215, xy: [0.463, -0.064], yaw: 2.705, max_regions: 1}
environment: {kind: table, height: 0.889, distance: 0.289}
method: ellipsoid
