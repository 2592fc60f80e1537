# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 33_ring_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/33_ring.stl, mass: 0.117, xy: [0.541, -0.166], yaw: 0.982, max_regions: 1}
environment: {kind: table, height: 0.43, distance: 0.324}
method: ellipsoid
