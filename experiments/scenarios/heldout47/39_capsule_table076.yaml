# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 39_capsule_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/39_capsule.stl, mass: 0.528, xy: [0.519, -0.146], yaw: 5.746, max_regions: 1}
environment: {kind: table, height: 0.756, distance: 0.352}
method: ellipsoid
