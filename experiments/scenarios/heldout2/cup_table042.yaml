# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: cup_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout2/meshes/cup.obj, mass: 0.2, xy: [0.45, -0.2], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.42, distance: 0.3}
method: ellipsoid
