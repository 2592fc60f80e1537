# The forty-third held-out set: 40 scenes drawn at random by make_heldout4.py (seed 47) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout43/planner_heldout43.yaml
name: planner_heldout43
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_table100.yaml
    - 01_prism6_shelf047.yaml
    - 02_capsule_table082.yaml
    - 03_prism4_table087.yaml
    - 04_sphere_shelf070.yaml
    - 05_ellipsoid_table052.yaml
    - 06_can_table055.yaml
    - 07_ellipsoid_shelf108.yaml
    - 08_ring_table097.yaml
    - 09_roll_table086.yaml
    - 10_capsule_shelf080.yaml
    - 11_revolved_table104.yaml
    - 12_sphere_shelf071.yaml
    - 13_capsule_table103.yaml
    - 14_roll_table071.yaml
    - 15_can_table102.yaml
    - 16_can_shelf095.yaml
    - 17_prism8_table061.yaml
    - 18_capsule_lying_shelf074.yaml
    - 19_box_table062.yaml
    - 20_prism7_table047.yaml
    - 21_prism3_table059.yaml
    - 22_can_shelf114.yaml
    - 23_ring_table074.yaml
    - 24_roll_shelf100.yaml
    - 25_revolved_shelf052.yaml
    - 26_roll_table101.yaml
    - 27_revolved_table107.yaml
    - 28_ring_table043.yaml
    - 29_capsule_lying_table099.yaml
    - 30_roll_table067.yaml
    - 31_sphere_table061.yaml
    - 32_sphere_table074.yaml
    - 33_sphere_table041.yaml
    - 34_can_table041.yaml
    - 35_ring_table047.yaml
    - 36_prism6_table059.yaml
    - 37_prism6_table067.yaml
    - 38_can_table093.yaml
    - 39_capsule_lying_shelf068.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout43
