# The forty-ninth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 53) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout49/planner_heldout49.yaml
name: planner_heldout49
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_roll_shelf090.yaml
    - 01_roll_shelf050.yaml
    - 02_capsule_table075.yaml
    - 03_prism4_table109.yaml
    - 04_roll_table086.yaml
    - 05_ellipsoid_table071.yaml
    - 06_capsule_lying_shelf052.yaml
    - 07_capsule_lying_table072.yaml
    - 08_roll_shelf104.yaml
    - 09_ring_shelf085.yaml
    - 10_box_shelf119.yaml
    - 11_ring_shelf049.yaml
    - 12_prism3_table043.yaml
    - 13_revolved_shelf119.yaml
    - 14_box_shelf042.yaml
    - 15_can_table059.yaml
    - 16_ring_table047.yaml
    - 17_can_table106.yaml
    - 18_roll_shelf049.yaml
    - 19_box_table041.yaml
    - 20_capsule_lying_table099.yaml
    - 21_revolved_shelf045.yaml
    - 22_can_shelf045.yaml
    - 23_ring_shelf054.yaml
    - 24_capsule_shelf092.yaml
    - 25_prism6_shelf071.yaml
    - 26_roll_table042.yaml
    - 27_can_shelf060.yaml
    - 28_roll_table058.yaml
    - 29_prism4_table099.yaml
    - 30_ring_shelf105.yaml
    - 31_ring_shelf088.yaml
    - 32_box_shelf119.yaml
    - 33_ring_shelf070.yaml
    - 34_capsule_table085.yaml
    - 35_prism8_table066.yaml
    - 36_ring_table070.yaml
    - 37_capsule_lying_table060.yaml
    - 38_roll_shelf052.yaml
    - 39_prism6_shelf091.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout49
