# The fifth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 5) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout5/planner_heldout5.yaml
name: planner_heldout5
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_prism7_table043.yaml
    - 01_box_table074.yaml
    - 02_roll_table072.yaml
    - 03_ring_shelf077.yaml
    - 04_prism4_shelf064.yaml
    - 05_capsule_lying_table066.yaml
    - 06_can_table048.yaml
    - 07_revolved_table102.yaml
    - 08_sphere_table076.yaml
    - 09_ring_shelf110.yaml
    - 10_ellipsoid_table071.yaml
    - 11_revolved_shelf065.yaml
    - 12_ring_shelf106.yaml
    - 13_prism4_table058.yaml
    - 14_ellipsoid_table094.yaml
    - 15_ring_table052.yaml
    - 16_roll_table079.yaml
    - 17_capsule_lying_table090.yaml
    - 18_box_table054.yaml
    - 19_ellipsoid_table055.yaml
    - 20_capsule_lying_table078.yaml
    - 21_prism5_table061.yaml
    - 22_ring_table081.yaml
    - 23_revolved_shelf106.yaml
    - 24_prism4_shelf065.yaml
    - 25_can_shelf116.yaml
    - 26_box_table089.yaml
    - 27_roll_table099.yaml
    - 28_roll_shelf071.yaml
    - 29_revolved_shelf041.yaml
    - 30_can_table084.yaml
    - 31_box_table065.yaml
    - 32_roll_table097.yaml
    - 33_prism3_table067.yaml
    - 34_ellipsoid_shelf091.yaml
    - 35_box_shelf083.yaml
    - 36_roll_table093.yaml
    - 37_capsule_lying_table094.yaml
    - 38_box_shelf094.yaml
    - 39_ring_table080.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout5
