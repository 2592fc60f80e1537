# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 09_ring_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/09_ring.stl, mass: 0.035, xy: [0.457, -0.259], yaw: 3.727, max_regions: 1}
environment: {kind: table, height: 0.719, distance: 0.29}
method: ellipsoid
