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
    diameter: 0.03
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_ip
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    posture:
      thumb_rot: 0.7467
      thumb_abd: 0.26215
      thumb_mcp: 0.6056
      thumb_ip: 0.33392
      thumb_dip: 0.33392
      index_abd: 0.0
      index_mcp: 0.67592
      index_pip: 0.46588
      index_dip: 0.46588
      middle_abd: 0.0
      middle_mcp: 0.53448
      middle_pip: 0.70155
      middle_dip: 0.70155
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
        - 0.08658
        - 0.3
        - 0.3
      min:
        center:
        - 0.085
        - -0.016
        - 0.07
        edges:
        - 0.005
        - 0.042
        - 0.01
      des:
        center:
        - 0.085
        - -0.016
        - 0.07
        edges:
        - 0.03
        - 0.052
        - 0.03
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
    diameter: 0.045
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_ip
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    posture:
      thumb_rot: 0.47864
      thumb_abd: 0.41174
      thumb_mcp: 0.84137
      thumb_ip: 0.34548
      thumb_dip: 0.34548
      index_abd: -0.0
      index_mcp: 0.67107
      index_pip: 0.40935
      index_dip: 0.40935
      middle_abd: 0.0
      middle_mcp: 0.52821
      middle_pip: 0.64838
      middle_dip: 0.64838
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.0825
        - 0.0
        - 0.155
        edges:
        - 0.10223
        - 0.3
        - 0.3
      min:
        center:
        - 0.0825
        - -0.016
        - 0.07
        edges:
        - 0.005
        - 0.042
        - 0.01
      des:
        center:
        - 0.0825
        - -0.016
        - 0.07
        edges:
        - 0.045
        - 0.052
        - 0.045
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
    diameter: 0.055
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_ip
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    posture:
      thumb_rot: 0.26667
      thumb_abd: 0.63786
      thumb_mcp: 1.08258
      thumb_ip: 0.1617
      thumb_dip: 0.1617
      index_abd: -0.0
      index_mcp: 0.5081
      index_pip: 0.44791
      index_dip: 0.44791
      middle_abd: 0.0
      middle_mcp: 0.44724
      middle_pip: 0.60911
      middle_dip: 0.60911
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.0875
        - 0.0
        - 0.155
        edges:
        - 0.11309
        - 0.3
        - 0.3
      min:
        center:
        - 0.0875
        - -0.016
        - 0.065
        edges:
        - 0.01934
        - 0.042
        - 0.01
      des:
        center:
        - 0.0875
        - -0.016
        - 0.065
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
  fingertip4-small:
    kind: fingertip4
    size: small
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.03
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_ip
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_pip
      direction: 1.0
    posture:
      thumb_rot: 0.7467
      thumb_abd: 0.26215
      thumb_mcp: 0.6056
      thumb_ip: 0.33392
      thumb_dip: 0.33392
      index_abd: 0.0
      index_mcp: 0.67592
      index_pip: 0.46588
      index_dip: 0.46588
      middle_abd: 0.0
      middle_mcp: 0.53448
      middle_pip: 0.70155
      middle_dip: 0.70155
      third_abd: 0.0
      third_mcp: 0.65928
      third_pip: 0.46393
      third_dip: 0.46393
    grc:
      max:
        center:
        - 0.085
        - 0.0
        - 0.155
        edges:
        - 0.08592
        - 0.3
        - 0.3
      min:
        center:
        - 0.085
        - 0.0
        - 0.07
        edges:
        - 0.005
        - 0.074
        - 0.01
      des:
        center:
        - 0.085
        - 0.0
        - 0.07
        edges:
        - 0.03
        - 0.084
        - 0.03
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
    diameter: 0.045
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_ip
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_pip
      direction: 1.0
    posture:
      thumb_rot: 0.47864
      thumb_abd: 0.41174
      thumb_mcp: 0.84137
      thumb_ip: 0.34548
      thumb_dip: 0.34548
      index_abd: -0.0
      index_mcp: 0.67107
      index_pip: 0.40935
      index_dip: 0.40935
      middle_abd: 0.0
      middle_mcp: 0.52821
      middle_pip: 0.64838
      middle_dip: 0.64838
      third_abd: 0.0
      third_mcp: 0.64937
      third_pip: 0.41302
      third_dip: 0.41302
    grc:
      max:
        center:
        - 0.0825
        - 0.0
        - 0.155
        edges:
        - 0.10142
        - 0.3
        - 0.3
      min:
        center:
        - 0.0825
        - 0.0
        - 0.07
        edges:
        - 0.005
        - 0.074
        - 0.01
      des:
        center:
        - 0.0825
        - 0.0
        - 0.07
        edges:
        - 0.045
        - 0.084
        - 0.045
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
    diameter: 0.055
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_ip
      direction: -1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    - finger: third
      link: third_distal
      joint: third_pip
      direction: 1.0
    posture:
      thumb_rot: 0.26667
      thumb_abd: 0.63786
      thumb_mcp: 1.08258
      thumb_ip: 0.1617
      thumb_dip: 0.1617
      index_abd: -0.0
      index_mcp: 0.5081
      index_pip: 0.44791
      index_dip: 0.44791
      middle_abd: 0.0
      middle_mcp: 0.44724
      middle_pip: 0.60911
      middle_dip: 0.60911
      third_abd: 0.0
      third_mcp: 0.48923
      third_pip: 0.4489
      third_dip: 0.4489
    grc:
      max:
        center:
        - 0.0875
        - 0.0
        - 0.155
        edges:
        - 0.11223
        - 0.3
        - 0.3
      min:
        center:
        - 0.0875
        - 0.0
        - 0.065
        edges:
        - 0.01943
        - 0.074
        - 0.01
      des:
        center:
        - 0.0875
        - 0.0
        - 0.065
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
      joint: thumb_abd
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
      thumb_rot: 1.18515
      thumb_abd: -0.10292
      thumb_mcp: -0.2
      thumb_ip: 1.33238
      thumb_dip: 1.33238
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
        - 0.09935
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.031
        edges:
        - 0.02344
        - 0.074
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
      joint: thumb_abd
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
      thumb_rot: 1.13603
      thumb_abd: -0.23021
      thumb_mcp: -0.08415
      thumb_ip: 1.23743
      thumb_dip: 1.23743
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
        - 0.11561
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.0385
        edges:
        - 0.03043
        - 0.074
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
      joint: thumb_mcp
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
      thumb_rot: 1.0296
      thumb_abd: -0.34122
      thumb_mcp: 0.15098
      thumb_ip: 1.07652
      thumb_dip: 1.07652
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
        - 0.12913
        - 0.3
        - 0.3
      min:
        center:
        - 0.07
        - 0.0
        - 0.046
        edges:
        - 0.04465
        - 0.074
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
