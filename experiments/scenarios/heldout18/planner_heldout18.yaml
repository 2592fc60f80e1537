# The eighteenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 22) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout18/planner_heldout18.yaml
name: planner_heldout18
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_roll_shelf113.yaml
    - 01_ring_table044.yaml
    - 02_prism8_table080.yaml
    - 03_capsule_shelf063.yaml
    - 04_revolved_shelf044.yaml
    - 05_capsule_lying_table073.yaml
    - 06_prism7_table088.yaml
    - 07_roll_table089.yaml
    - 08_can_shelf071.yaml
    - 09_roll_table102.yaml
    - 10_ring_shelf089.yaml
    - 11_prism7_shelf065.yaml
    - 12_capsule_lying_table089.yaml
    - 13_can_table101.yaml
    - 14_capsule_lying_shelf106.yaml
    - 15_revolved_table058.yaml
    - 16_ring_table046.yaml
    - 17_revolved_shelf083.yaml
    - 18_roll_shelf049.yaml
    - 19_ellipsoid_table100.yaml
    - 20_roll_table058.yaml
    - 21_roll_shelf102.yaml
    - 22_ellipsoid_shelf085.yaml
    - 23_box_table081.yaml
    - 24_box_shelf115.yaml
    - 25_prism4_table081.yaml
    - 26_can_shelf090.yaml
    - 27_capsule_lying_shelf097.yaml
    - 28_capsule_table105.yaml
    - 29_can_shelf118.yaml
    - 30_ellipsoid_table046.yaml
    - 31_can_table053.yaml
    - 32_capsule_lying_shelf041.yaml
    - 33_prism7_shelf115.yaml
    - 34_box_shelf042.yaml
    - 35_box_table070.yaml
    - 36_capsule_shelf042.yaml
    - 37_ring_table073.yaml
    - 38_ring_shelf051.yaml
    - 39_box_table094.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout18
