# The forty-fourth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 48) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout44/planner_heldout44.yaml
name: planner_heldout44
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_box_table094.yaml
    - 01_can_shelf105.yaml
    - 02_box_shelf068.yaml
    - 03_sphere_shelf040.yaml
    - 04_sphere_table063.yaml
    - 05_ring_table104.yaml
    - 06_box_shelf100.yaml
    - 07_ring_table104.yaml
    - 08_ellipsoid_table079.yaml
    - 09_can_shelf078.yaml
    - 10_can_table084.yaml
    - 11_box_shelf086.yaml
    - 12_ring_shelf105.yaml
    - 13_ring_table075.yaml
    - 14_can_shelf116.yaml
    - 15_box_table055.yaml
    - 16_can_shelf058.yaml
    - 17_roll_table066.yaml
    - 18_ring_shelf119.yaml
    - 19_ellipsoid_table098.yaml
    - 20_ellipsoid_table042.yaml
    - 21_prism7_shelf092.yaml
    - 22_ellipsoid_table086.yaml
    - 23_capsule_lying_table108.yaml
    - 24_revolved_shelf057.yaml
    - 25_revolved_shelf076.yaml
    - 26_roll_table102.yaml
    - 27_ring_table068.yaml
    - 28_capsule_lying_table060.yaml
    - 29_can_table071.yaml
    - 30_capsule_lying_table092.yaml
    - 31_revolved_table092.yaml
    - 32_can_shelf084.yaml
    - 33_ring_table043.yaml
    - 34_capsule_lying_shelf116.yaml
    - 35_revolved_shelf057.yaml
    - 36_prism5_table080.yaml
    - 37_ellipsoid_table108.yaml
    - 38_prism6_shelf070.yaml
    - 39_revolved_table093.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout44
