# The fourteenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 18) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout14/planner_heldout14.yaml
name: planner_heldout14
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_shelf086.yaml
    - 01_ring_shelf058.yaml
    - 02_box_table045.yaml
    - 03_revolved_table091.yaml
    - 04_roll_table069.yaml
    - 05_box_shelf104.yaml
    - 06_can_table095.yaml
    - 07_revolved_table084.yaml
    - 08_ring_table079.yaml
    - 09_ring_table075.yaml
    - 10_ring_table090.yaml
    - 11_sphere_table109.yaml
    - 12_ellipsoid_shelf050.yaml
    - 13_capsule_shelf087.yaml
    - 14_can_shelf116.yaml
    - 15_revolved_table072.yaml
    - 16_box_table089.yaml
    - 17_sphere_table063.yaml
    - 18_ring_shelf056.yaml
    - 19_can_table048.yaml
    - 20_capsule_lying_table042.yaml
    - 21_ring_shelf060.yaml
    - 22_ring_table077.yaml
    - 23_capsule_shelf051.yaml
    - 24_revolved_table101.yaml
    - 25_box_shelf115.yaml
    - 26_revolved_table093.yaml
    - 27_prism8_shelf110.yaml
    - 28_roll_table063.yaml
    - 29_box_table078.yaml
    - 30_capsule_lying_table108.yaml
    - 31_roll_shelf047.yaml
    - 32_roll_table044.yaml
    - 33_box_shelf057.yaml
    - 34_roll_table097.yaml
    - 35_box_table049.yaml
    - 36_ellipsoid_shelf103.yaml
    - 37_can_table065.yaml
    - 38_ring_table062.yaml
    - 39_revolved_table069.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout14
