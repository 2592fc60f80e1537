# The thirty-eighth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 42) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout38/planner_heldout38.yaml
name: planner_heldout38
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_shelf103.yaml
    - 01_prism7_shelf106.yaml
    - 02_box_shelf113.yaml
    - 03_roll_table084.yaml
    - 04_sphere_table063.yaml
    - 05_revolved_shelf044.yaml
    - 06_prism5_table041.yaml
    - 07_sphere_table052.yaml
    - 08_ellipsoid_shelf088.yaml
    - 09_roll_table041.yaml
    - 10_roll_table082.yaml
    - 11_sphere_shelf116.yaml
    - 12_capsule_lying_table062.yaml
    - 13_box_shelf055.yaml
    - 14_ring_table055.yaml
    - 15_roll_table096.yaml
    - 16_ellipsoid_shelf047.yaml
    - 17_box_table064.yaml
    - 18_ring_shelf061.yaml
    - 19_revolved_shelf072.yaml
    - 20_ring_table097.yaml
    - 21_ring_shelf088.yaml
    - 22_ellipsoid_shelf076.yaml
    - 23_prism6_table081.yaml
    - 24_roll_table064.yaml
    - 25_revolved_table058.yaml
    - 26_prism6_table043.yaml
    - 27_prism3_shelf056.yaml
    - 28_ring_shelf081.yaml
    - 29_ellipsoid_shelf064.yaml
    - 30_roll_table068.yaml
    - 31_sphere_table088.yaml
    - 32_roll_table056.yaml
    - 33_revolved_shelf070.yaml
    - 34_roll_shelf058.yaml
    - 35_capsule_lying_shelf110.yaml
    - 36_can_shelf100.yaml
    - 37_sphere_table080.yaml
    - 38_can_shelf050.yaml
    - 39_ellipsoid_shelf082.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout38
