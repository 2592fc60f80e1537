# The twenty-third held-out set: 40 scenes drawn at random by make_heldout4.py (seed 27) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout23/planner_heldout23.yaml
name: planner_heldout23
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_table054.yaml
    - 01_can_shelf084.yaml
    - 02_box_table054.yaml
    - 03_ellipsoid_table081.yaml
    - 04_sphere_shelf050.yaml
    - 05_capsule_shelf110.yaml
    - 06_ring_table100.yaml
    - 07_capsule_shelf070.yaml
    - 08_revolved_shelf049.yaml
    - 09_ring_table044.yaml
    - 10_roll_table074.yaml
    - 11_ring_table101.yaml
    - 12_ellipsoid_shelf065.yaml
    - 13_roll_table049.yaml
    - 14_prism3_table041.yaml
    - 15_box_shelf092.yaml
    - 16_ellipsoid_shelf087.yaml
    - 17_roll_shelf083.yaml
    - 18_sphere_table060.yaml
    - 19_ring_table079.yaml
    - 20_revolved_table090.yaml
    - 21_roll_shelf110.yaml
    - 22_roll_shelf050.yaml
    - 23_box_shelf058.yaml
    - 24_can_shelf054.yaml
    - 25_ring_table042.yaml
    - 26_capsule_lying_table077.yaml
    - 27_capsule_table102.yaml
    - 28_capsule_lying_table047.yaml
    - 29_revolved_table064.yaml
    - 30_roll_table104.yaml
    - 31_can_table051.yaml
    - 32_prism6_table081.yaml
    - 33_can_shelf106.yaml
    - 34_revolved_table046.yaml
    - 35_can_shelf067.yaml
    - 36_roll_shelf119.yaml
    - 37_can_table061.yaml
    - 38_can_shelf094.yaml
    - 39_prism4_table078.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout23
