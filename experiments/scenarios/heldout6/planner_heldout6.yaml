# The sixth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 6) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout6/planner_heldout6.yaml
name: planner_heldout6
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_sphere_shelf066.yaml
    - 01_can_shelf088.yaml
    - 02_capsule_lying_table069.yaml
    - 03_can_shelf117.yaml
    - 04_box_shelf095.yaml
    - 05_ellipsoid_shelf095.yaml
    - 06_prism4_shelf096.yaml
    - 07_roll_shelf093.yaml
    - 08_box_table055.yaml
    - 09_prism3_table048.yaml
    - 10_can_shelf042.yaml
    - 11_ring_table086.yaml
    - 12_sphere_table043.yaml
    - 13_revolved_table065.yaml
    - 14_ring_shelf097.yaml
    - 15_roll_shelf062.yaml
    - 16_can_table057.yaml
    - 17_prism8_table058.yaml
    - 18_revolved_table106.yaml
    - 19_roll_table098.yaml
    - 20_prism7_shelf076.yaml
    - 21_ring_table066.yaml
    - 22_ellipsoid_table044.yaml
    - 23_can_shelf089.yaml
    - 24_capsule_lying_shelf080.yaml
    - 25_ellipsoid_table096.yaml
    - 26_revolved_table079.yaml
    - 27_roll_shelf110.yaml
    - 28_ellipsoid_table061.yaml
    - 29_box_table091.yaml
    - 30_ellipsoid_table101.yaml
    - 31_capsule_lying_table077.yaml
    - 32_prism3_table106.yaml
    - 33_can_table049.yaml
    - 34_can_table101.yaml
    - 35_roll_table083.yaml
    - 36_sphere_shelf073.yaml
    - 37_capsule_lying_shelf049.yaml
    - 38_prism4_shelf095.yaml
    - 39_ring_shelf058.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout6
