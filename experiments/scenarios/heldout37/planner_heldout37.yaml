# The thirty-seventh held-out set: 40 scenes drawn at random by make_heldout4.py (seed 41) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout37/planner_heldout37.yaml
name: planner_heldout37
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_prism8_table082.yaml
    - 01_capsule_table096.yaml
    - 02_ellipsoid_table059.yaml
    - 03_ellipsoid_table099.yaml
    - 04_roll_table061.yaml
    - 05_revolved_shelf110.yaml
    - 06_can_shelf057.yaml
    - 07_prism8_shelf110.yaml
    - 08_ellipsoid_shelf060.yaml
    - 09_capsule_shelf078.yaml
    - 10_box_table101.yaml
    - 11_prism7_table068.yaml
    - 12_can_table109.yaml
    - 13_box_shelf116.yaml
    - 14_ring_table109.yaml
    - 15_roll_table071.yaml
    - 16_prism8_table055.yaml
    - 17_capsule_lying_table052.yaml
    - 18_revolved_table043.yaml
    - 19_box_table080.yaml
    - 20_prism7_table040.yaml
    - 21_can_shelf052.yaml
    - 22_can_shelf071.yaml
    - 23_box_table055.yaml
    - 24_box_shelf068.yaml
    - 25_box_shelf117.yaml
    - 26_box_table067.yaml
    - 27_box_shelf073.yaml
    - 28_prism5_table052.yaml
    - 29_revolved_table067.yaml
    - 30_capsule_lying_shelf114.yaml
    - 31_can_table062.yaml
    - 32_sphere_table066.yaml
    - 33_ring_table104.yaml
    - 34_roll_shelf053.yaml
    - 35_capsule_lying_table070.yaml
    - 36_can_shelf120.yaml
    - 37_can_table110.yaml
    - 38_prism5_shelf119.yaml
    - 39_roll_shelf108.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout37
