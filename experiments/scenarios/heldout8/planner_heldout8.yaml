# The eighth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 8) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout8/planner_heldout8.yaml
name: planner_heldout8
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_prism4_table066.yaml
    - 01_roll_table051.yaml
    - 02_can_table054.yaml
    - 03_capsule_table102.yaml
    - 04_capsule_lying_shelf117.yaml
    - 05_can_table070.yaml
    - 06_can_table082.yaml
    - 07_roll_shelf082.yaml
    - 08_box_table097.yaml
    - 09_ring_table088.yaml
    - 10_can_shelf083.yaml
    - 11_revolved_table106.yaml
    - 12_capsule_table060.yaml
    - 13_ring_table055.yaml
    - 14_ring_shelf086.yaml
    - 15_revolved_shelf044.yaml
    - 16_roll_table048.yaml
    - 17_revolved_shelf113.yaml
    - 18_ellipsoid_table070.yaml
    - 19_ring_table049.yaml
    - 20_prism8_shelf095.yaml
    - 21_capsule_table102.yaml
    - 22_roll_table070.yaml
    - 23_sphere_table049.yaml
    - 24_ellipsoid_shelf091.yaml
    - 25_prism6_table104.yaml
    - 26_ring_table053.yaml
    - 27_roll_table042.yaml
    - 28_can_table092.yaml
    - 29_revolved_table081.yaml
    - 30_sphere_table078.yaml
    - 31_prism4_table075.yaml
    - 32_sphere_table084.yaml
    - 33_box_shelf120.yaml
    - 34_roll_shelf057.yaml
    - 35_capsule_lying_shelf040.yaml
    - 36_revolved_shelf075.yaml
    - 37_ring_table107.yaml
    - 38_ring_table096.yaml
    - 39_revolved_table081.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout8
