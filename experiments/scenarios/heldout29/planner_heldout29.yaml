# The twenty-ninth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 33) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout29/planner_heldout29.yaml
name: planner_heldout29
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_shelf075.yaml
    - 01_box_table073.yaml
    - 02_ring_table072.yaml
    - 03_prism7_shelf057.yaml
    - 04_capsule_shelf112.yaml
    - 05_can_shelf057.yaml
    - 06_ellipsoid_shelf093.yaml
    - 07_sphere_table073.yaml
    - 08_can_shelf062.yaml
    - 09_prism6_table082.yaml
    - 10_can_table093.yaml
    - 11_box_table046.yaml
    - 12_can_shelf082.yaml
    - 13_prism4_table079.yaml
    - 14_capsule_shelf084.yaml
    - 15_can_shelf114.yaml
    - 16_ring_shelf114.yaml
    - 17_can_shelf058.yaml
    - 18_capsule_shelf052.yaml
    - 19_box_table106.yaml
    - 20_can_table102.yaml
    - 21_ellipsoid_table080.yaml
    - 22_roll_table052.yaml
    - 23_ellipsoid_shelf077.yaml
    - 24_can_shelf116.yaml
    - 25_can_table076.yaml
    - 26_box_table093.yaml
    - 27_revolved_shelf071.yaml
    - 28_capsule_shelf116.yaml
    - 29_ellipsoid_table094.yaml
    - 30_revolved_table053.yaml
    - 31_can_shelf045.yaml
    - 32_can_shelf068.yaml
    - 33_ring_shelf077.yaml
    - 34_roll_shelf072.yaml
    - 35_prism8_shelf068.yaml
    - 36_can_shelf068.yaml
    - 37_can_table100.yaml
    - 38_can_table051.yaml
    - 39_capsule_shelf062.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout29
