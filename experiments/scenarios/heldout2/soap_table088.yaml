# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: soap_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout2/meshes/soap.obj, mass: 0.12, xy: [0.44, -0.24], yaw: -0.4, max_regions: 1}
environment: {kind: table, height: 0.88, distance: 0.3}
method: ellipsoid
