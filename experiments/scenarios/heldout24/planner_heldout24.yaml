# The twenty-fourth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 28) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout24/planner_heldout24.yaml
name: planner_heldout24
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_prism8_shelf116.yaml
    - 01_prism5_shelf054.yaml
    - 02_box_table097.yaml
    - 03_revolved_shelf086.yaml
    - 04_box_table109.yaml
    - 05_roll_table092.yaml
    - 06_can_table069.yaml
    - 07_box_table064.yaml
    - 08_sphere_table053.yaml
    - 09_box_table100.yaml
    - 10_box_shelf041.yaml
    - 11_can_shelf061.yaml
    - 12_roll_table071.yaml
    - 13_revolved_table071.yaml
    - 14_box_shelf077.yaml
    - 15_prism6_shelf049.yaml
    - 16_revolved_table086.yaml
    - 17_roll_table077.yaml
    - 18_box_table106.yaml
    - 19_prism7_table049.yaml
    - 20_ellipsoid_table086.yaml
    - 21_revolved_shelf050.yaml
    - 22_prism7_shelf074.yaml
    - 23_capsule_lying_table099.yaml
    - 24_prism6_shelf084.yaml
    - 25_roll_shelf054.yaml
    - 26_sphere_table097.yaml
    - 27_sphere_table070.yaml
    - 28_ring_shelf052.yaml
    - 29_prism8_shelf097.yaml
    - 30_prism5_table046.yaml
    - 31_box_table057.yaml
    - 32_box_table069.yaml
    - 33_ellipsoid_shelf119.yaml
    - 34_ring_shelf052.yaml
    - 35_prism5_table052.yaml
    - 36_can_table107.yaml
    - 37_prism5_table042.yaml
    - 38_ellipsoid_shelf056.yaml
    - 39_prism5_shelf114.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout24
