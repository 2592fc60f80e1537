# The thirty-first held-out set: 40 scenes drawn at random by make_heldout4.py (seed 35) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout31/planner_heldout31.yaml
name: planner_heldout31
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_table104.yaml
    - 01_revolved_shelf068.yaml
    - 02_can_shelf106.yaml
    - 03_prism3_table064.yaml
    - 04_capsule_lying_table048.yaml
    - 05_ring_table096.yaml
    - 06_can_shelf082.yaml
    - 07_sphere_table083.yaml
    - 08_capsule_lying_shelf072.yaml
    - 09_capsule_table040.yaml
    - 10_capsule_lying_shelf119.yaml
    - 11_ring_table070.yaml
    - 12_can_table057.yaml
    - 13_prism8_table084.yaml
    - 14_ring_shelf051.yaml
    - 15_can_table101.yaml
    - 16_box_table109.yaml
    - 17_prism6_shelf067.yaml
    - 18_box_table043.yaml
    - 19_can_table082.yaml
    - 20_box_table046.yaml
    - 21_ring_table045.yaml
    - 22_ring_table075.yaml
    - 23_prism6_shelf107.yaml
    - 24_prism6_table101.yaml
    - 25_box_table094.yaml
    - 26_ring_shelf045.yaml
    - 27_sphere_shelf063.yaml
    - 28_capsule_lying_shelf070.yaml
    - 29_sphere_shelf073.yaml
    - 30_ellipsoid_table096.yaml
    - 31_roll_table058.yaml
    - 32_box_table090.yaml
    - 33_capsule_shelf107.yaml
    - 34_can_table081.yaml
    - 35_can_table055.yaml
    - 36_ring_table067.yaml
    - 37_revolved_shelf077.yaml
    - 38_revolved_table083.yaml
    - 39_box_table078.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout31
