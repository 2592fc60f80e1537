# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 12_capsule_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/12_capsule.stl, mass: 0.207, xy: [0.422, 0.081], yaw: 1.698, max_regions: 1}
environment: {kind: table, height: 0.6, distance: 0.289}
method: ellipsoid
