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
      joint: thumb_ip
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
      thumb_rot: 0.17934
      thumb_abd: 0.8
      thumb_mcp: 0.18218
      thumb_ip: 1.03044
      thumb_dip: 1.03044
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
        - 0.07545
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - -0.016
        - 0.045
        edges:
        - 0.005
        - 0.052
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
      joint: thumb_abd
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    posture:
      thumb_rot: 1.18392
      thumb_abd: -0.03985
      thumb_mcp: -0.2
      thumb_ip: 1.12848
      thumb_dip: 1.12848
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
        - 0.10142
        - 0.3
        - 0.3
      min:
        center:
        - 0.085
        - -0.016
        - 0.045
        edges:
        - 0.01809
        - 0.052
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
      joint: thumb_abd
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_mcp
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_mcp
      direction: 1.0
    posture:
      thumb_rot: 1.17615
      thumb_abd: 0.00644
      thumb_mcp: -0.2
      thumb_ip: 1.07455
      thumb_dip: 1.07455
      index_abd: 0.0
      index_mcp: 0.04504
      index_pip: 0.5606
      index_dip: 0.5606
      middle_abd: 0.0
      middle_mcp: 0.04729
      middle_pip: 0.65571
      middle_dip: 0.65571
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
        - 0.11341
        - 0.3
        - 0.3
      min:
        center:
        - 0.1
        - -0.016
        - 0.045
        edges:
        - 0.04136
        - 0.052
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
      joint: thumb_ip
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
      thumb_rot: 0.17934
      thumb_abd: 0.8
      thumb_mcp: 0.18218
      thumb_ip: 1.03044
      thumb_dip: 1.03044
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
        - 0.07536
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.045
        edges:
        - 0.005
        - 0.084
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
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.18392
      thumb_abd: -0.03985
      thumb_mcp: -0.2
      thumb_ip: 1.12848
      thumb_dip: 1.12848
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
        - 0.1018
        - 0.3
        - 0.3
      min:
        center:
        - 0.085
        - 0.0
        - 0.045
        edges:
        - 0.01805
        - 0.084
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
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.17615
      thumb_abd: 0.00644
      thumb_mcp: -0.2
      thumb_ip: 1.07455
      thumb_dip: 1.07455
      index_abd: 0.0
      index_mcp: 0.04504
      index_pip: 0.5606
      index_dip: 0.5606
      middle_abd: 0.0
      middle_mcp: 0.04729
      middle_pip: 0.65571
      middle_dip: 0.65571
      third_abd: -0.0
      third_mcp: 0.03269
      third_pip: 0.55744
      third_dip: 0.55744
    grc:
      max:
        center:
        - 0.1
        - 0.0
        - 0.155
        edges:
        - 0.11294
        - 0.3
        - 0.3
      min:
        center:
        - 0.1
        - 0.0
        - 0.045
        edges:
        - 0.04179
        - 0.084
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
      joint: thumb_ip
      direction: -1.0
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
      thumb_rot: 0.32994
      thumb_abd: 0.8
      thumb_mcp: -0.2
      thumb_ip: 1.21518
      thumb_dip: 1.21518
      index_abd: -0.0003
      index_mcp: 0.3372
      index_pip: 0.81404
      index_dip: 0.81404
      middle_abd: 0.0
      middle_mcp: 0.40344
      middle_pip: 0.95599
      middle_dip: 0.95599
      third_abd: 0.0001
      third_mcp: 0.30311
      third_pip: 0.81207
      third_dip: 0.81207
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.09437
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.031
        edges:
        - 0.0305
        - 0.084
        - 0.01
      des:
        center:
        - 0.07
        - 0.0
        - 0.031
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
      joint: thumb_ip
      direction: -1.0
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
      thumb_rot: 0.31374
      thumb_abd: 0.8
      thumb_mcp: -0.2
      thumb_ip: 1.25135
      thumb_dip: 1.25135
      index_abd: -2.0e-05
      index_mcp: 0.30991
      index_pip: 0.66874
      index_dip: 0.66874
      middle_abd: 0.0006
      middle_mcp: 0.36127
      middle_pip: 0.79184
      middle_dip: 0.79184
      third_abd: 0.00022
      third_mcp: 0.28165
      third_pip: 0.66781
      third_dip: 0.66781
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.1123
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.0385
        edges:
        - 0.03646
        - 0.084
        - 0.01
      des:
        center:
        - 0.07
        - 0.0
        - 0.0385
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
      joint: thumb_ip
      direction: -1.0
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
      thumb_rot: 0.29307
      thumb_abd: 0.8
      thumb_mcp: -0.2
      thumb_ip: 1.28397
      thumb_dip: 1.28397
      index_abd: 2.0e-05
      index_mcp: 0.29065
      index_pip: 0.56196
      index_dip: 0.56196
      middle_abd: 7.0e-05
      middle_mcp: 0.33187
      middle_pip: 0.67125
      middle_dip: 0.67125
      third_abd: 0.00048
      third_mcp: 0.26648
      third_pip: 0.5613
      third_dip: 0.5613
    grc:
      max:
        center:
        - 0.07
        - 0.0
        - 0.155
        edges:
        - 0.12921
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.046
        edges:
        - 0.04486
        - 0.084
        - 0.01
      des:
        center:
        - 0.07
        - 0.0
        - 0.046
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
