# The thirtieth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 34) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout30/planner_heldout30.yaml
name: planner_heldout30
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_shelf112.yaml
    - 01_prism7_table056.yaml
    - 02_revolved_shelf058.yaml
    - 03_roll_shelf055.yaml
    - 04_can_table064.yaml
    - 05_ring_shelf088.yaml
    - 06_capsule_lying_shelf108.yaml
    - 07_can_table094.yaml
    - 08_revolved_shelf070.yaml
    - 09_ring_shelf062.yaml
    - 10_box_shelf102.yaml
    - 11_revolved_shelf041.yaml
    - 12_box_shelf057.yaml
    - 13_roll_table108.yaml
    - 14_prism6_table061.yaml
    - 15_roll_table096.yaml
    - 16_ring_table096.yaml
    - 17_roll_table064.yaml
    - 18_box_shelf113.yaml
    - 19_prism5_table085.yaml
    - 20_ring_table097.yaml
    - 21_box_table056.yaml
    - 22_roll_shelf058.yaml
    - 23_prism6_shelf049.yaml
    - 24_box_table082.yaml
    - 25_roll_shelf096.yaml
    - 26_roll_shelf072.yaml
    - 27_box_table066.yaml
    - 28_box_table060.yaml
    - 29_prism5_table051.yaml
    - 30_sphere_shelf064.yaml
    - 31_roll_shelf081.yaml
    - 32_capsule_table101.yaml
    - 33_box_table102.yaml
    - 34_revolved_table055.yaml
    - 35_can_shelf065.yaml
    - 36_box_shelf048.yaml
    - 37_ellipsoid_table085.yaml
    - 38_can_table103.yaml
    - 39_revolved_table060.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout30
