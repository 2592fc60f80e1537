# The forty-first held-out set: 40 scenes drawn at random by make_heldout4.py (seed 45) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout41/planner_heldout41.yaml
name: planner_heldout41
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_shelf088.yaml
    - 01_ring_shelf069.yaml
    - 02_ring_table050.yaml
    - 03_ellipsoid_shelf046.yaml
    - 04_revolved_table063.yaml
    - 05_prism5_shelf114.yaml
    - 06_revolved_shelf113.yaml
    - 07_ring_table105.yaml
    - 08_ring_table071.yaml
    - 09_sphere_shelf067.yaml
    - 10_revolved_shelf078.yaml
    - 11_capsule_table053.yaml
    - 12_revolved_table045.yaml
    - 13_capsule_lying_shelf061.yaml
    - 14_capsule_table056.yaml
    - 15_revolved_shelf054.yaml
    - 16_revolved_shelf091.yaml
    - 17_ellipsoid_table050.yaml
    - 18_roll_table068.yaml
    - 19_ellipsoid_table105.yaml
    - 20_can_shelf042.yaml
    - 21_box_shelf096.yaml
    - 22_prism7_table090.yaml
    - 23_prism7_table045.yaml
    - 24_prism4_table105.yaml
    - 25_ring_shelf065.yaml
    - 26_sphere_table060.yaml
    - 27_revolved_table068.yaml
    - 28_box_shelf070.yaml
    - 29_box_shelf049.yaml
    - 30_prism5_table069.yaml
    - 31_prism4_table063.yaml
    - 32_prism6_shelf092.yaml
    - 33_box_shelf092.yaml
    - 34_sphere_shelf118.yaml
    - 35_box_shelf043.yaml
    - 36_capsule_lying_shelf089.yaml
    - 37_ring_table066.yaml
    - 38_capsule_shelf046.yaml
    - 39_capsule_table071.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout41
