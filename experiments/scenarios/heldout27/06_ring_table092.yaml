# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 06_ring_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/06_ring.stl, mass: 0.044, xy: [0.478, -0.263], yaw: 4.815, max_regions: 1}
environment: {kind: table, height: 0.919, distance: 0.379}
method: ellipsoid
