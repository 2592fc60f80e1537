# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 27_ring_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/27_ring.obj, mass: 0.052, xy: [0.45, 0.022], yaw: 1.492, max_regions: 1}
environment: {kind: table, height: 0.929, distance: 0.304}
method: ellipsoid
