hand: hdh
note: derived by `python -m graspbench.planner.styles`; palm frame, SI units
styles:
  fingertip3-small:
    kind: fingertip3
    size: small
    fingers:
    - thumb
    - index
    - middle
    diameter: 0.035
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    posture:
      thumb_rot: -0.08751
      thumb_abd: 0.8
      thumb_mcp: 0.53276
      thumb_ip: 0.53525
      thumb_dip: 0.53525
      index_abd: 0.0
      index_mcp: 0.26738
      index_pip: 1.02806
      index_dip: 1.02806
      middle_abd: 0.0
      middle_mcp: 0.2374
      middle_pip: 1.16318
      middle_dip: 1.16318
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.08356
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - -0.016
        - 0.045
        edges:
        - 0.005
        - 0.032
        - 0.01
      des:
        center:
        - 0.07
        - -0.016
        - 0.045
        edges:
        - 0.035
        - 0.052
        - 0.035
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.25
  fingertip3-mid:
    kind: fingertip3
    size: mid
    fingers:
    - thumb
    - index
    - middle
    diameter: 0.055
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    posture:
      thumb_rot: -0.08135
      thumb_abd: 0.8
      thumb_mcp: 0.55445
      thumb_ip: 0.44845
      thumb_dip: 0.44845
      index_abd: 0.0
      index_mcp: 0.21182
      index_pip: 0.73442
      index_dip: 0.73442
      middle_abd: 0.0
      middle_mcp: 0.12039
      middle_pip: 0.91905
      middle_dip: 0.91905
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.085
        - 0.0
        - 0.155
        edges:
        - 0.10022
        - 0.3
        - 0.3
      min:
        center:
        - 0.085
        - -0.016
        - 0.045
        edges:
        - 0.01809
        - 0.032
        - 0.01
      des:
        center:
        - 0.085
        - -0.016
        - 0.045
        edges:
        - 0.055
        - 0.052
        - 0.055
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.25
  fingertip3-large:
    kind: fingertip3
    size: large
    fingers:
    - thumb
    - index
    - middle
    diameter: 0.075
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    posture:
      thumb_rot: -0.07149
      thumb_abd: 0.8
      thumb_mcp: 0.58617
      thumb_ip: 0.35125
      thumb_dip: 0.35125
      index_abd: -0.0
      index_mcp: 0.45485
      index_pip: 0.18406
      index_dip: 0.18406
      middle_abd: 0.0
      middle_mcp: 0.20972
      middle_pip: 0.53638
      middle_dip: 0.53638
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.1
        - 0.0
        - 0.155
        edges:
        - 0.11931
        - 0.3
        - 0.3
      min:
        center:
        - 0.1
        - -0.016
        - 0.045
        edges:
        - 0.03781
        - 0.032
        - 0.01
      des:
        center:
        - 0.1
        - -0.016
        - 0.045
        edges:
        - 0.075
        - 0.052
        - 0.075
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.25
  fingertip4-small:
    kind: fingertip4
    size: small
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.035
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_mcp
      direction: 1.0
    posture:
      thumb_rot: -0.08751
      thumb_abd: 0.8
      thumb_mcp: 0.53276
      thumb_ip: 0.53525
      thumb_dip: 0.53525
      index_abd: 0.0
      index_mcp: 0.26738
      index_pip: 1.02806
      index_dip: 1.02806
      middle_abd: 0.0
      middle_mcp: 0.2374
      middle_pip: 1.16318
      middle_dip: 1.16318
      third_abd: 1.0e-05
      third_mcp: 0.24189
      third_pip: 1.02574
      third_dip: 1.02574
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.08347
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.045
        edges:
        - 0.005
        - 0.064
        - 0.01
      des:
        center:
        - 0.07
        - 0.0
        - 0.045
        edges:
        - 0.035
        - 0.084
        - 0.035
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.3
  fingertip4-mid:
    kind: fingertip4
    size: mid
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.055
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_mcp
      direction: 1.0
    posture:
      thumb_rot: -0.08135
      thumb_abd: 0.8
      thumb_mcp: 0.55445
      thumb_ip: 0.44845
      thumb_dip: 0.44845
      index_abd: 0.0
      index_mcp: 0.21182
      index_pip: 0.73442
      index_dip: 0.73442
      middle_abd: 0.0
      middle_mcp: 0.12039
      middle_pip: 0.91905
      middle_dip: 0.91905
      third_abd: 0.0
      third_mcp: 0.20138
      third_pip: 0.72426
      third_dip: 0.72426
    grc:
      max:
        center:
        - 0.085
        - 0.0
        - 0.155
        edges:
        - 0.1006
        - 0.3
        - 0.3
      min:
        center:
        - 0.085
        - 0.0
        - 0.045
        edges:
        - 0.01806
        - 0.064
        - 0.01
      des:
        center:
        - 0.085
        - 0.0
        - 0.045
        edges:
        - 0.055
        - 0.084
        - 0.055
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.3
  fingertip4-large:
    kind: fingertip4
    size: large
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.075
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_mcp
      direction: 1.0
    posture:
      thumb_rot: -0.07149
      thumb_abd: 0.8
      thumb_mcp: 0.58617
      thumb_ip: 0.35125
      thumb_dip: 0.35125
      index_abd: -0.0
      index_mcp: 0.45485
      index_pip: 0.18406
      index_dip: 0.18406
      middle_abd: 0.0
      middle_mcp: 0.20972
      middle_pip: 0.53638
      middle_dip: 0.53638
      third_abd: -0.0
      third_mcp: 0.46033
      third_pip: 0.16293
      third_dip: 0.16293
    grc:
      max:
        center:
        - 0.1
        - 0.0
        - 0.155
        edges:
        - 0.11914
        - 0.3
        - 0.3
      min:
        center:
        - 0.1
        - 0.0
        - 0.045
        edges:
        - 0.03788
        - 0.064
        - 0.01
      des:
        center:
        - 0.1
        - 0.0
        - 0.045
        edges:
        - 0.075
        - 0.084
        - 0.075
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.3
  envelope4-small:
    kind: envelope4
    size: small
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.05
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: 1.0
    - finger: index
      link: index_proximal
      joint: index_mcp
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_proximal
      joint: middle_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    - finger: third
      link: third_proximal
      joint: third_mcp
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_pip
      direction: 1.0
    posture:
      thumb_rot: 0.05356
      thumb_abd: 0.59285
      thumb_mcp: 0.32169
      thumb_ip: 0.28896
      thumb_dip: 0.28896
      index_abd: -0.00022
      index_mcp: 0.80575
      index_pip: 0.06885
      index_dip: 0.06885
      middle_abd: 0.0003
      middle_mcp: 0.80048
      middle_pip: 0.32211
      middle_dip: 0.32211
      third_abd: -0.00023
      third_mcp: 0.78852
      third_pip: 0.05902
      third_dip: 0.05902
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.09425
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.053
        edges:
        - 0.02772
        - 0.064
        - 0.01
      des:
        center:
        - 0.07
        - 0.0
        - 0.053
        edges:
        - 0.05
        - 0.084
        - 0.05
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.2
    - 1.5
  envelope4-mid:
    kind: envelope4
    size: mid
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.065
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: 1.0
    - finger: index
      link: index_proximal
      joint: index_mcp
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_proximal
      joint: middle_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    - finger: third
      link: third_proximal
      joint: third_mcp
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_pip
      direction: 1.0
    posture:
      thumb_rot: 0.05419
      thumb_abd: 0.55011
      thumb_mcp: 0.33161
      thumb_ip: 0.29066
      thumb_dip: 0.29066
      index_abd: -6.0e-05
      index_mcp: 0.77459
      index_pip: 0.0
      index_dip: 0.0
      middle_abd: 0.00025
      middle_mcp: 0.77754
      middle_pip: 0.15527
      middle_dip: 0.15527
      third_abd: -3.0e-05
      third_mcp: 0.75654
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.10836
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.0605
        edges:
        - 0.03149
        - 0.064
        - 0.01
      des:
        center:
        - 0.07
        - 0.0
        - 0.0605
        edges:
        - 0.065
        - 0.084
        - 0.065
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.2
    - 1.5
  envelope4-large:
    kind: envelope4
    size: large
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.08
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_mcp
      direction: 1.0
    - finger: index
      link: index_proximal
      joint: index_mcp
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_proximal
      joint: middle_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    - finger: third
      link: third_proximal
      joint: third_mcp
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_pip
      direction: 1.0
    posture:
      thumb_rot: 0.0539
      thumb_abd: 0.51119
      thumb_mcp: 0.33947
      thumb_ip: 0.29284
      thumb_dip: 0.29284
      index_abd: 0.0
      index_mcp: 0.73854
      index_pip: 0.0
      index_dip: 0.0
      middle_abd: -1.0e-05
      middle_mcp: 0.76031
      middle_pip: 0.04024
      middle_dip: 0.04024
      third_abd: -0.0002
      third_mcp: 0.72163
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.12365
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.068
        edges:
        - 0.03879
        - 0.064
        - 0.01
      des:
        center:
        - 0.07
        - 0.0
        - 0.068
        edges:
        - 0.08
        - 0.084
        - 0.08
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.2
    - 1.5
