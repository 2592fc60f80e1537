# The thirty-sixth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 40) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout36/planner_heldout36.yaml
name: planner_heldout36
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_table043.yaml
    - 01_ring_shelf081.yaml
    - 02_roll_shelf119.yaml
    - 03_can_shelf112.yaml
    - 04_roll_shelf106.yaml
    - 05_revolved_table047.yaml
    - 06_ring_shelf060.yaml
    - 07_can_shelf090.yaml
    - 08_ring_table049.yaml
    - 09_can_table051.yaml
    - 10_prism3_table045.yaml
    - 11_ellipsoid_table046.yaml
    - 12_prism5_shelf051.yaml
    - 13_ring_shelf075.yaml
    - 14_ellipsoid_shelf073.yaml
    - 15_sphere_shelf070.yaml
    - 16_ellipsoid_table055.yaml
    - 17_revolved_table077.yaml
    - 18_ring_table057.yaml
    - 19_sphere_table082.yaml
    - 20_roll_shelf098.yaml
    - 21_roll_shelf101.yaml
    - 22_revolved_table047.yaml
    - 23_roll_shelf076.yaml
    - 24_prism5_table055.yaml
    - 25_ring_table092.yaml
    - 26_revolved_table051.yaml
    - 27_prism7_shelf077.yaml
    - 28_ring_shelf077.yaml
    - 29_can_table068.yaml
    - 30_can_table049.yaml
    - 31_roll_shelf051.yaml
    - 32_roll_table098.yaml
    - 33_roll_table047.yaml
    - 34_roll_shelf095.yaml
    - 35_can_shelf096.yaml
    - 36_ring_table088.yaml
    - 37_prism8_table051.yaml
    - 38_roll_shelf070.yaml
    - 39_ellipsoid_shelf057.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout36
