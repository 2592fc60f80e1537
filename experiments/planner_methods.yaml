# Force-closure checks inside the planner: every check plans the same seeded object poses.
# Run: graspbench plan --experiment experiments/planner_methods.yaml   (a few minutes)
name: planner_methods
seed: 0
methods: all
options:
  ellipsoid: {variant: two, threshold: 0.01}
dataset:
  scenarios:
    - experiments/scenarios/can_breast.yaml
    - experiments/scenarios/can_waist.yaml
  poses: 3
  jitter_xy: 0.03
  jitter_yaw: 3.14159
  set: {planner: {max_time: 4.0}}
out: results/planner/planner_methods
