# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 32_sphere_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/32_sphere.stl, mass: 0.328, xy: [0.519, -0.292], yaw: 3.93, max_regions: 1}
environment: {kind: table, height: 0.691, distance: 0.331}
method: ellipsoid
