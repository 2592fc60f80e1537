# The thirty-second held-out set: 40 scenes drawn at random by make_heldout4.py (seed 36) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout32/planner_heldout32.yaml
name: planner_heldout32
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_sphere_table101.yaml
    - 01_can_table072.yaml
    - 02_box_shelf060.yaml
    - 03_can_shelf064.yaml
    - 04_sphere_table085.yaml
    - 05_roll_table080.yaml
    - 06_ellipsoid_shelf120.yaml
    - 07_ring_table078.yaml
    - 08_roll_table055.yaml
    - 09_revolved_table083.yaml
    - 10_capsule_table072.yaml
    - 11_box_table053.yaml
    - 12_can_table102.yaml
    - 13_capsule_shelf116.yaml
    - 14_prism7_shelf098.yaml
    - 15_box_shelf049.yaml
    - 16_prism4_table108.yaml
    - 17_roll_table095.yaml
    - 18_prism5_shelf104.yaml
    - 19_box_table056.yaml
    - 20_roll_table054.yaml
    - 21_ring_shelf048.yaml
    - 22_can_shelf053.yaml
    - 23_revolved_shelf119.yaml
    - 24_sphere_table105.yaml
    - 25_roll_table071.yaml
    - 26_capsule_lying_shelf070.yaml
    - 27_capsule_lying_table075.yaml
    - 28_ring_table051.yaml
    - 29_capsule_shelf111.yaml
    - 30_ellipsoid_shelf062.yaml
    - 31_revolved_shelf044.yaml
    - 32_sphere_table077.yaml
    - 33_revolved_shelf044.yaml
    - 34_prism4_shelf050.yaml
    - 35_ring_shelf112.yaml
    - 36_capsule_table078.yaml
    - 37_box_table095.yaml
    - 38_sphere_table057.yaml
    - 39_capsule_lying_table091.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout32
