# The forty-eighth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 52) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout48/planner_heldout48.yaml
name: planner_heldout48
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_table041.yaml
    - 01_ring_table058.yaml
    - 02_prism3_table089.yaml
    - 03_box_table103.yaml
    - 04_ring_table086.yaml
    - 05_capsule_shelf112.yaml
    - 06_ring_table068.yaml
    - 07_ellipsoid_table103.yaml
    - 08_can_shelf088.yaml
    - 09_revolved_table054.yaml
    - 10_can_table078.yaml
    - 11_prism7_shelf106.yaml
    - 12_box_table044.yaml
    - 13_revolved_table063.yaml
    - 14_prism4_shelf090.yaml
    - 15_revolved_table081.yaml
    - 16_sphere_shelf103.yaml
    - 17_roll_table049.yaml
    - 18_roll_table097.yaml
    - 19_capsule_table041.yaml
    - 20_sphere_shelf108.yaml
    - 21_capsule_table078.yaml
    - 22_roll_table061.yaml
    - 23_roll_shelf089.yaml
    - 24_ring_shelf055.yaml
    - 25_capsule_lying_shelf119.yaml
    - 26_capsule_shelf104.yaml
    - 27_sphere_table095.yaml
    - 28_can_table065.yaml
    - 29_ellipsoid_shelf056.yaml
    - 30_revolved_table055.yaml
    - 31_roll_table049.yaml
    - 32_ring_shelf089.yaml
    - 33_box_table085.yaml
    - 34_roll_table062.yaml
    - 35_ring_table100.yaml
    - 36_capsule_lying_table079.yaml
    - 37_roll_shelf086.yaml
    - 38_prism4_shelf054.yaml
    - 39_revolved_table075.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout48
