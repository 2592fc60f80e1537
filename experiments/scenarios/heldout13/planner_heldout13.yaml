# The thirteenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 16) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout13/planner_heldout13.yaml
name: planner_heldout13
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_shelf044.yaml
    - 01_sphere_table047.yaml
    - 02_box_table076.yaml
    - 03_prism3_table068.yaml
    - 04_prism7_table066.yaml
    - 05_ellipsoid_table053.yaml
    - 06_prism8_table088.yaml
    - 07_can_shelf084.yaml
    - 08_box_shelf086.yaml
    - 09_roll_table074.yaml
    - 10_revolved_table088.yaml
    - 11_can_shelf042.yaml
    - 12_sphere_shelf104.yaml
    - 13_revolved_table074.yaml
    - 14_prism4_table062.yaml
    - 15_box_shelf120.yaml
    - 16_prism3_table055.yaml
    - 17_revolved_table069.yaml
    - 18_prism4_shelf078.yaml
    - 19_prism7_table110.yaml
    - 20_can_table080.yaml
    - 21_roll_table091.yaml
    - 22_roll_table089.yaml
    - 23_capsule_table079.yaml
    - 24_can_shelf057.yaml
    - 25_ring_table071.yaml
    - 26_roll_table043.yaml
    - 27_sphere_table085.yaml
    - 28_capsule_table054.yaml
    - 29_can_table047.yaml
    - 30_ellipsoid_shelf065.yaml
    - 31_capsule_lying_table105.yaml
    - 32_can_table064.yaml
    - 33_roll_table066.yaml
    - 34_prism8_shelf106.yaml
    - 35_revolved_shelf056.yaml
    - 36_capsule_table078.yaml
    - 37_ellipsoid_table070.yaml
    - 38_roll_shelf056.yaml
    - 39_sphere_table094.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout13
