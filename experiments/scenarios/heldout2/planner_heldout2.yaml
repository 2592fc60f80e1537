# The second held-out set: 12 scenes written before any result of them was seen and never used
# to tune the planner (user meshes made from trimesh primitives by meshes/make_meshes.py, and
# built-in objects at other heights, places and yaws). Each is planned with the exact check at
# 3 seeded poses (the scenario's own, then the object moved by up to 3 cm and turned about the
# vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout2/planner_heldout2.yaml
name: planner_heldout2
seed: 0
methods: [socp]
dataset:
  scenarios:
    - egg_table060.yaml
    - soap_table088.yaml
    - ball_shelf070.yaml
    - cup_table042.yaml
    - prism_table102.yaml
    - tin_shelf115.yaml
    - can350_table048.yaml
    - bottle_table092.yaml
    - capsule_shelf052.yaml
    - juice_left_table068.yaml
    - mug_shelf082.yaml
    - thin_far_table078.yaml
  poses: 3
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout2
