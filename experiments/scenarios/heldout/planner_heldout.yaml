# Held-out scenes: written before the planner's whole body was judged on them and never used
# to tune it. Each is planned with the exact check at 3 seeded poses (the scenario's own, then
# the object moved by up to 3 cm and turned about the vertical).
# Run: graspbench plan --experiment experiments/scenarios/heldout/planner_heldout.yaml
name: planner_heldout
seed: 0
methods: [socp]
dataset:
  scenarios:
    - cube_table045.yaml
    - mug_table095.yaml
    - capsule_shelf100.yaml
    - juice_table055.yaml
    - hex_shelf060.yaml
    - thin_table105.yaml
    - can350_shelf110.yaml
    - bottle_table065.yaml
    - pebble_shelf090.yaml
    - box_left_table080.yaml
    - can_far_table070.yaml
    - cube_yaw_table100.yaml
  poses: 3
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout
