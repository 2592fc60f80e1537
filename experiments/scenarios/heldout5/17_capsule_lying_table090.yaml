# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 17_capsule_lying_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/17_capsule_lying.obj, mass: 0.141, xy: [0.547, -0.031], yaw: 6.271, max_regions: 1}
environment: {kind: table, height: 0.903, distance: 0.347}
method: ellipsoid
