# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: roll_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/roll.obj, mass: 0.2, xy: [0.47, -0.18], yaw: 1.9, max_regions: 1}
environment: {kind: table, height: 0.83, distance: 0.31}
method: ellipsoid
