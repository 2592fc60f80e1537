# The third held-out set: 12 scenes written before any result of them was seen and never used
# to tune the planner (nine user meshes made from trimesh primitives by meshes/make_meshes.py:
# a ring, a cone, a pentagonal prism, a lying roll, a pear, a door wedge, a dice, a tall slab
# and an icosahedron; three built-in objects at new heights, places, yaws and masses). Each is
# planned with the exact check at 3 seeded poses (the scenario's own, then the object moved by
# up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout3/planner_heldout3.yaml
name: planner_heldout3
seed: 0
methods: [socp]
dataset:
  scenarios:
    - ring_table062.yaml
    - cone_shelf095.yaml
    - penta_table046.yaml
    - roll_table083.yaml
    - pear_table108.yaml
    - wedge_shelf045.yaml
    - dice_table074.yaml
    - slab_shelf065.yaml
    - gem_table055.yaml
    - juice_shelf118.yaml
    - can350_left_table040.yaml
    - capsule_far_table098.yaml
  poses: 3
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout3
