# The eleventh held-out set: 40 scenes drawn at random by make_heldout4.py (seed 14) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout11/planner_heldout11.yaml
name: planner_heldout11
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_box_shelf072.yaml
    - 01_can_table107.yaml
    - 02_capsule_table086.yaml
    - 03_capsule_lying_shelf108.yaml
    - 04_box_shelf094.yaml
    - 05_can_shelf087.yaml
    - 06_box_table081.yaml
    - 07_can_table041.yaml
    - 08_roll_table041.yaml
    - 09_box_shelf078.yaml
    - 10_ellipsoid_shelf054.yaml
    - 11_box_table109.yaml
    - 12_can_table053.yaml
    - 13_prism3_shelf057.yaml
    - 14_sphere_shelf099.yaml
    - 15_can_table064.yaml
    - 16_ring_table095.yaml
    - 17_box_table080.yaml
    - 18_capsule_shelf072.yaml
    - 19_box_table061.yaml
    - 20_ellipsoid_table072.yaml
    - 21_prism7_table080.yaml
    - 22_ellipsoid_table110.yaml
    - 23_can_table061.yaml
    - 24_sphere_table084.yaml
    - 25_capsule_table078.yaml
    - 26_sphere_shelf080.yaml
    - 27_sphere_table079.yaml
    - 28_capsule_lying_shelf053.yaml
    - 29_roll_table088.yaml
    - 30_ring_shelf093.yaml
    - 31_capsule_lying_table103.yaml
    - 32_revolved_shelf076.yaml
    - 33_roll_table049.yaml
    - 34_capsule_shelf068.yaml
    - 35_roll_table081.yaml
    - 36_sphere_table098.yaml
    - 37_can_shelf112.yaml
    - 38_ring_table048.yaml
    - 39_ring_table050.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout11
