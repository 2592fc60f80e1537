# The thirty-third held-out set: 40 scenes drawn at random by make_heldout4.py (seed 37) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout33/planner_heldout33.yaml
name: planner_heldout33
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_box_table053.yaml
    - 01_roll_table060.yaml
    - 02_roll_table074.yaml
    - 03_prism6_table051.yaml
    - 04_ring_table107.yaml
    - 05_capsule_lying_table054.yaml
    - 06_revolved_shelf098.yaml
    - 07_revolved_table050.yaml
    - 08_roll_shelf057.yaml
    - 09_revolved_table074.yaml
    - 10_box_shelf056.yaml
    - 11_sphere_shelf108.yaml
    - 12_prism8_table084.yaml
    - 13_roll_shelf114.yaml
    - 14_revolved_shelf095.yaml
    - 15_can_shelf080.yaml
    - 16_sphere_table088.yaml
    - 17_can_shelf057.yaml
    - 18_capsule_table101.yaml
    - 19_roll_table087.yaml
    - 20_revolved_table086.yaml
    - 21_revolved_shelf116.yaml
    - 22_capsule_lying_shelf102.yaml
    - 23_ring_shelf067.yaml
    - 24_box_table086.yaml
    - 25_box_table079.yaml
    - 26_roll_shelf071.yaml
    - 27_capsule_lying_table061.yaml
    - 28_box_shelf106.yaml
    - 29_prism7_table071.yaml
    - 30_prism7_shelf074.yaml
    - 31_revolved_shelf101.yaml
    - 32_ellipsoid_table098.yaml
    - 33_revolved_table086.yaml
    - 34_can_shelf059.yaml
    - 35_revolved_table049.yaml
    - 36_box_table100.yaml
    - 37_prism5_table108.yaml
    - 38_prism3_shelf100.yaml
    - 39_prism7_table052.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout33
