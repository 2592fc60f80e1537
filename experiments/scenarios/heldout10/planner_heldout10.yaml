# The tenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 12) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout10/planner_heldout10.yaml
name: planner_heldout10
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_table058.yaml
    - 01_ring_shelf055.yaml
    - 02_prism5_shelf072.yaml
    - 03_prism8_table071.yaml
    - 04_box_shelf099.yaml
    - 05_revolved_shelf065.yaml
    - 06_box_table055.yaml
    - 07_revolved_table057.yaml
    - 08_sphere_shelf087.yaml
    - 09_revolved_shelf094.yaml
    - 10_ring_table105.yaml
    - 11_roll_table083.yaml
    - 12_roll_shelf101.yaml
    - 13_prism7_shelf093.yaml
    - 14_box_table084.yaml
    - 15_ellipsoid_shelf055.yaml
    - 16_revolved_table059.yaml
    - 17_ring_shelf091.yaml
    - 18_roll_table061.yaml
    - 19_box_table057.yaml
    - 20_ellipsoid_table061.yaml
    - 21_sphere_table099.yaml
    - 22_ellipsoid_shelf074.yaml
    - 23_ring_table041.yaml
    - 24_revolved_table079.yaml
    - 25_ring_table046.yaml
    - 26_ring_table054.yaml
    - 27_roll_shelf120.yaml
    - 28_revolved_table055.yaml
    - 29_prism3_table077.yaml
    - 30_revolved_table043.yaml
    - 31_roll_shelf113.yaml
    - 32_ellipsoid_shelf114.yaml
    - 33_revolved_table067.yaml
    - 34_revolved_shelf058.yaml
    - 35_ring_shelf077.yaml
    - 36_capsule_shelf093.yaml
    - 37_capsule_table052.yaml
    - 38_ring_table053.yaml
    - 39_roll_table077.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout10
