# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: gem_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/gem.stl, mass: 0.15, xy: [0.55, -0.05], yaw: 0.3, max_regions: 1}
environment: {kind: table, height: 0.55, distance: 0.32}
method: ellipsoid
