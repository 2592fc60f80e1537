# The planner beyond the seed's five scenes: boxes, a mug, a thin rod, a capsule, two user
# meshes, tables from 0.4 to 1.1 m, fridge shelves from 0.4 to 1.2 m, cans to the left, far
# away and turned; every installed check, each accepted grasp also required to pass the exact
# socp test (accept: exact). Pose 0 of every scenario is its own.
# Run: graspbench plan --experiment experiments/planner_general.yaml
name: planner_general
seed: 0
methods: all
options:
  ellipsoid: {variant: two, threshold: 0.01}  # the authors' plugin, as the scenarios use it
  linf_hull: {edges: 4}  # 4^m Minkowski points; 7 envelope contacts exceed its guard
dataset:
  scenarios:
    - scenarios/box_table075.yaml
    - scenarios/box_table100.yaml
    - scenarios/mug_table072.yaml
    - scenarios/thin_table080.yaml
    - scenarios/capsule_table070.yaml
    - scenarios/can_table040.yaml
    - scenarios/can_table050.yaml
    - scenarios/can_table060.yaml
    - scenarios/can_table090.yaml
    - scenarios/can_table110.yaml
    - scenarios/can_left.yaml
    - scenarios/can_far.yaml
    - scenarios/juice_yaw.yaml
    - scenarios/bottle_shelf040.yaml
    - scenarios/can_shelf080.yaml
    - scenarios/cube_shelf120.yaml
    - scenarios/pebble_table075.yaml
    - scenarios/hex_table085.yaml
  poses: 1
  set: {planner: {accept: exact}}
out: results/planner/planner_general
