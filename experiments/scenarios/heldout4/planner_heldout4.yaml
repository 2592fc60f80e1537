# The fourth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 4) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout4/planner_heldout4.yaml
name: planner_heldout4
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_prism8_shelf054.yaml
    - 01_sphere_shelf106.yaml
    - 02_revolved_table078.yaml
    - 03_box_shelf102.yaml
    - 04_sphere_table096.yaml
    - 05_can_shelf075.yaml
    - 06_revolved_table071.yaml
    - 07_roll_shelf078.yaml
    - 08_box_table089.yaml
    - 09_can_shelf101.yaml
    - 10_ring_table087.yaml
    - 11_roll_table079.yaml
    - 12_box_shelf049.yaml
    - 13_box_table105.yaml
    - 14_ring_table069.yaml
    - 15_can_table073.yaml
    - 16_prism6_table081.yaml
    - 17_ellipsoid_table062.yaml
    - 18_prism6_shelf044.yaml
    - 19_roll_table070.yaml
    - 20_prism5_table094.yaml
    - 21_roll_shelf070.yaml
    - 22_sphere_table058.yaml
    - 23_prism7_table047.yaml
    - 24_ring_shelf040.yaml
    - 25_capsule_lying_table074.yaml
    - 26_can_shelf073.yaml
    - 27_roll_table092.yaml
    - 28_ellipsoid_table091.yaml
    - 29_ring_table078.yaml
    - 30_capsule_lying_table107.yaml
    - 31_can_shelf118.yaml
    - 32_revolved_table058.yaml
    - 33_box_shelf090.yaml
    - 34_ellipsoid_table041.yaml
    - 35_capsule_lying_table080.yaml
    - 36_prism6_shelf046.yaml
    - 37_ellipsoid_table083.yaml
    - 38_ellipsoid_shelf101.yaml
    - 39_revolved_table052.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout4
