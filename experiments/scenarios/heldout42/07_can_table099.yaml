# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 07_can_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/07_can.obj, mass: 0.416, xy: [0.512, 0.112], yaw: 0.486, max_regions: 1}
environment: {kind: table, height: 0.986, distance: 0.285}
method: ellipsoid
