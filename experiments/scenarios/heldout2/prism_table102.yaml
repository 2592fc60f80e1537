# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: prism_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout2/meshes/prism.stl, mass: 0.1, xy: [0.43, -0.26], yaw: 0.9, max_regions: 1}
environment: {kind: table, height: 1.02, distance: 0.3}
method: ellipsoid
