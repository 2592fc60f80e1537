# The thirty-fourth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 38) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout34/planner_heldout34.yaml
name: planner_heldout34
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_box_table087.yaml
    - 01_prism4_table098.yaml
    - 02_revolved_shelf098.yaml
    - 03_prism6_shelf102.yaml
    - 04_prism8_shelf116.yaml
    - 05_sphere_table082.yaml
    - 06_ring_shelf040.yaml
    - 07_ring_shelf077.yaml
    - 08_can_table052.yaml
    - 09_box_table074.yaml
    - 10_roll_shelf059.yaml
    - 11_revolved_shelf082.yaml
    - 12_prism8_table079.yaml
    - 13_sphere_shelf070.yaml
    - 14_ring_table108.yaml
    - 15_prism4_shelf052.yaml
    - 16_box_shelf117.yaml
    - 17_revolved_shelf042.yaml
    - 18_ellipsoid_table065.yaml
    - 19_can_shelf099.yaml
    - 20_sphere_table093.yaml
    - 21_can_table096.yaml
    - 22_ring_shelf120.yaml
    - 23_capsule_shelf042.yaml
    - 24_ring_shelf090.yaml
    - 25_can_table089.yaml
    - 26_ellipsoid_shelf068.yaml
    - 27_ring_shelf101.yaml
    - 28_revolved_table061.yaml
    - 29_capsule_lying_table089.yaml
    - 30_capsule_lying_shelf046.yaml
    - 31_prism7_shelf052.yaml
    - 32_box_table044.yaml
    - 33_ring_table078.yaml
    - 34_roll_table101.yaml
    - 35_ellipsoid_shelf078.yaml
    - 36_prism8_shelf105.yaml
    - 37_ring_table054.yaml
    - 38_roll_table078.yaml
    - 39_sphere_shelf115.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout34
