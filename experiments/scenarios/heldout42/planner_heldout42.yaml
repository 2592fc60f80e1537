# The forty-second held-out set: 40 scenes drawn at random by make_heldout4.py (seed 46) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout42/planner_heldout42.yaml
name: planner_heldout42
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_lying_shelf081.yaml
    - 01_prism4_table085.yaml
    - 02_ring_shelf094.yaml
    - 03_capsule_lying_shelf070.yaml
    - 04_capsule_table048.yaml
    - 05_sphere_shelf044.yaml
    - 06_ellipsoid_shelf088.yaml
    - 07_can_table099.yaml
    - 08_ring_table044.yaml
    - 09_roll_table059.yaml
    - 10_revolved_table053.yaml
    - 11_box_table095.yaml
    - 12_can_table050.yaml
    - 13_roll_shelf049.yaml
    - 14_revolved_table064.yaml
    - 15_roll_shelf044.yaml
    - 16_roll_shelf116.yaml
    - 17_prism3_table051.yaml
    - 18_revolved_table042.yaml
    - 19_ring_shelf078.yaml
    - 20_roll_table100.yaml
    - 21_ellipsoid_shelf094.yaml
    - 22_capsule_lying_table104.yaml
    - 23_sphere_shelf052.yaml
    - 24_prism6_table102.yaml
    - 25_prism3_shelf061.yaml
    - 26_can_table064.yaml
    - 27_roll_shelf115.yaml
    - 28_can_table048.yaml
    - 29_box_shelf092.yaml
    - 30_ellipsoid_shelf097.yaml
    - 31_prism7_table109.yaml
    - 32_can_shelf107.yaml
    - 33_capsule_lying_shelf114.yaml
    - 34_ellipsoid_shelf079.yaml
    - 35_roll_table050.yaml
    - 36_box_table108.yaml
    - 37_box_table073.yaml
    - 38_ring_table061.yaml
    - 39_box_table041.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout42
