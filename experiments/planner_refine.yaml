# What the optional refinement (planner.refine: casadi/Ipopt on the ellipsoid margin, kept only
# if socp passes and the margin rose) gains and costs: the can scenarios, seeded poses, ellipsoid.
# Run: graspbench plan --experiment experiments/planner_refine.yaml   (under a minute)
name: planner_refine
seed: 0
methods: [ellipsoid]
options:
  ellipsoid: {variant: one, threshold: 0.01}  # the seed's eq. (9)-(10), as the scenarios use it
dataset:
  scenarios:
    - scenarios/can_breast.yaml
    - scenarios/can_waist.yaml
    - scenarios/can_heavy.yaml
  poses: 3
  jitter_xy: 0.03
  jitter_yaw: 3.14159
  set: {planner: {refine: true}}
out: results/planner/planner_refine
