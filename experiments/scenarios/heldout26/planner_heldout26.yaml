# The twenty-sixth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 30) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout26/planner_heldout26.yaml
name: planner_heldout26
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_table048.yaml
    - 01_roll_shelf104.yaml
    - 02_prism7_shelf107.yaml
    - 03_ellipsoid_table093.yaml
    - 04_box_table074.yaml
    - 05_revolved_table072.yaml
    - 06_capsule_table057.yaml
    - 07_capsule_lying_table095.yaml
    - 08_ring_shelf049.yaml
    - 09_ring_table072.yaml
    - 10_box_table079.yaml
    - 11_ellipsoid_table077.yaml
    - 12_sphere_table055.yaml
    - 13_prism4_table088.yaml
    - 14_ellipsoid_table096.yaml
    - 15_revolved_shelf097.yaml
    - 16_revolved_table066.yaml
    - 17_sphere_table040.yaml
    - 18_roll_shelf057.yaml
    - 19_capsule_lying_table077.yaml
    - 20_capsule_lying_table050.yaml
    - 21_revolved_table046.yaml
    - 22_prism6_shelf084.yaml
    - 23_prism3_table048.yaml
    - 24_roll_table101.yaml
    - 25_box_table063.yaml
    - 26_can_shelf045.yaml
    - 27_box_table055.yaml
    - 28_box_shelf048.yaml
    - 29_roll_table045.yaml
    - 30_revolved_shelf092.yaml
    - 31_can_shelf104.yaml
    - 32_sphere_table069.yaml
    - 33_sphere_table067.yaml
    - 34_ellipsoid_table057.yaml
    - 35_revolved_shelf057.yaml
    - 36_roll_table069.yaml
    - 37_ring_table085.yaml
    - 38_roll_shelf103.yaml
    - 39_capsule_lying_table090.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout26
