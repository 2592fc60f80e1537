# The forty-fifth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 49) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout45/planner_heldout45.yaml
name: planner_heldout45
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_shelf120.yaml
    - 01_can_shelf085.yaml
    - 02_capsule_shelf103.yaml
    - 03_capsule_shelf088.yaml
    - 04_prism4_table069.yaml
    - 05_prism4_table054.yaml
    - 06_revolved_table042.yaml
    - 07_capsule_lying_shelf084.yaml
    - 08_roll_table108.yaml
    - 09_ring_table104.yaml
    - 10_roll_table068.yaml
    - 11_capsule_table097.yaml
    - 12_ellipsoid_shelf044.yaml
    - 13_roll_shelf101.yaml
    - 14_revolved_table087.yaml
    - 15_prism6_table075.yaml
    - 16_prism4_table074.yaml
    - 17_roll_table084.yaml
    - 18_revolved_table040.yaml
    - 19_sphere_table085.yaml
    - 20_box_shelf093.yaml
    - 21_prism5_table053.yaml
    - 22_revolved_shelf088.yaml
    - 23_can_table069.yaml
    - 24_ring_table045.yaml
    - 25_ring_shelf054.yaml
    - 26_ellipsoid_shelf050.yaml
    - 27_capsule_table093.yaml
    - 28_box_shelf074.yaml
    - 29_ring_shelf097.yaml
    - 30_capsule_lying_shelf081.yaml
    - 31_ring_table105.yaml
    - 32_box_shelf054.yaml
    - 33_roll_table085.yaml
    - 34_revolved_table073.yaml
    - 35_prism3_table090.yaml
    - 36_roll_shelf044.yaml
    - 37_capsule_shelf087.yaml
    - 38_can_shelf068.yaml
    - 39_revolved_shelf042.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout45
