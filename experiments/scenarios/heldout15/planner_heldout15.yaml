# The fifteenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 19) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout15/planner_heldout15.yaml
name: planner_heldout15
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_table062.yaml
    - 01_capsule_lying_shelf100.yaml
    - 02_can_shelf059.yaml
    - 03_roll_shelf087.yaml
    - 04_can_table042.yaml
    - 05_box_table085.yaml
    - 06_prism8_table058.yaml
    - 07_can_table086.yaml
    - 08_capsule_lying_table054.yaml
    - 09_can_table088.yaml
    - 10_capsule_shelf097.yaml
    - 11_sphere_shelf052.yaml
    - 12_sphere_table090.yaml
    - 13_sphere_table100.yaml
    - 14_ellipsoid_shelf104.yaml
    - 15_sphere_shelf104.yaml
    - 16_roll_table072.yaml
    - 17_prism7_shelf083.yaml
    - 18_box_table064.yaml
    - 19_sphere_table058.yaml
    - 20_capsule_lying_shelf110.yaml
    - 21_can_shelf054.yaml
    - 22_ellipsoid_shelf111.yaml
    - 23_ring_table095.yaml
    - 24_box_table043.yaml
    - 25_box_table105.yaml
    - 26_box_shelf041.yaml
    - 27_can_table064.yaml
    - 28_roll_table099.yaml
    - 29_box_table051.yaml
    - 30_box_shelf118.yaml
    - 31_roll_table092.yaml
    - 32_prism4_shelf061.yaml
    - 33_roll_table042.yaml
    - 34_prism7_table044.yaml
    - 35_prism6_table096.yaml
    - 36_capsule_table042.yaml
    - 37_ring_shelf101.yaml
    - 38_capsule_shelf089.yaml
    - 39_roll_shelf053.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout15
