hand: hdh
note: derived by `python -m graspbench.planner.styles`; palm frame, SI units
mass_basis:
  fingertip3: '0-0.25 kg: the seed''s setting (its 0.15 kg can plans fingertip3/4)'
  fingertip4: '0-0.30 kg: the seed''s setting (its 0.35 kg can plans envelope4)'
  envelope4: '0.20-1.5 kg: the seed''s setting (its 0.35 kg can and 0.5 kg bottle plan it)'
  envelope3: '0.20-1.07 kg: from 0.2 kg as envelope4 (lighter objects take the fingertip styles); up to
    envelope4''s 1.5 kg scaled by the contact links that carry the load at the same fmax each, 5 of 7'
  pinch4: '0 up to the weight its reference contacts hold along the approach (the object hanging below
    the palm) at friction 0.5 and fmax 5 N, measured by max_held_mass for each size: one thumb contact
    caps the squeeze at fmax, so friction on the two faces carries at most 2 mu fmax = 5 N (0.51 kg),
    less where the thumb and fingers touch at unequal depths; Algorithm 1 also checks the weight at each
    grasp found (WEIGHT_CHECKED_KINDS)'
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
      joint: thumb_mcp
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
      thumb_rot: 1.33276
      thumb_abd: 0.04292
      thumb_mcp: 0.13646
      thumb_ip: 0.47355
      thumb_dip: 0.47355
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
        - 0.0771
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
      joint: thumb_abd
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    posture:
      thumb_rot: 1.12415
      thumb_abd: -0.01579
      thumb_mcp: 0.42327
      thumb_ip: 0.49185
      thumb_dip: 0.49185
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
        - 0.10805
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
      joint: thumb_abd
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    posture:
      thumb_rot: 1.14738
      thumb_abd: -0.02667
      thumb_mcp: 0.3119
      thumb_ip: 0.62978
      thumb_dip: 0.62978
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
        - 0.1153
        - 0.3
        - 0.3
      min:
        center:
        - 0.0875
        - -0.016
        - 0.065
        edges:
        - 0.01335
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
  fingertip3-xlarge:
    kind: fingertip3
    size: xlarge
    fingers:
    - thumb
    - index
    - middle
    diameter: 0.08
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_abd
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    posture:
      thumb_rot: 0.94241
      thumb_abd: -0.0442
      thumb_mcp: 0.67244
      thumb_ip: 0.54882
      thumb_dip: 0.54882
      index_abd: 0.0
      index_mcp: 0.347
      index_pip: 0.43889
      index_dip: 0.43889
      middle_abd: -0.0
      middle_mcp: 0.33536
      middle_pip: 0.52816
      middle_dip: 0.52816
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.09
        - 0.0
        - 0.155
        edges:
        - 0.13035
        - 0.3
        - 0.3
      min:
        center:
        - 0.09
        - -0.016
        - 0.065
        edges:
        - 0.04164
        - 0.042
        - 0.01
      des:
        center:
        - 0.09
        - -0.016
        - 0.065
        edges:
        - 0.08
        - 0.052
        - 0.08
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.25
  fingertip3-xxlarge:
    kind: fingertip3
    size: xxlarge
    fingers:
    - thumb
    - index
    - middle
    diameter: 0.095
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_abd
      direction: 1.0
    - finger: index
      link: index_distal
      joint: index_pip
      direction: 1.0
    - finger: middle
      link: middle_distal
      joint: middle_pip
      direction: 1.0
    posture:
      thumb_rot: 1.21249
      thumb_abd: -0.21521
      thumb_mcp: 0.15618
      thumb_ip: 0.87032
      thumb_dip: 0.87032
      index_abd: 0.0
      index_mcp: 0.24331
      index_pip: 0.44152
      index_dip: 0.44152
      middle_abd: -0.0
      middle_mcp: 0.24459
      middle_pip: 0.50572
      middle_dip: 0.50572
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.0925
        - 0.0
        - 0.155
        edges:
        - 0.13852
        - 0.3
        - 0.3
      min:
        center:
        - 0.0925
        - -0.016
        - 0.065
        edges:
        - 0.05238
        - 0.042
        - 0.01
      des:
        center:
        - 0.0925
        - -0.016
        - 0.065
        edges:
        - 0.095
        - 0.052
        - 0.095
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
      joint: thumb_mcp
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
      thumb_rot: 1.40593
      thumb_abd: 0.0473
      thumb_mcp: 0.39539
      thumb_ip: 0.28416
      thumb_dip: 0.28416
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
        - 0.07897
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
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.26362
      thumb_abd: 0.01555
      thumb_mcp: 0.61167
      thumb_ip: 0.27946
      thumb_dip: 0.27946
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
        - 0.1076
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
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.25614
      thumb_abd: 0.01768
      thumb_mcp: 0.61215
      thumb_ip: 0.32991
      thumb_dip: 0.32991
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
        - 0.11448
        - 0.3
        - 0.3
      min:
        center:
        - 0.0875
        - 0.0
        - 0.065
        edges:
        - 0.01394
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
  fingertip4-xlarge:
    kind: fingertip4
    size: xlarge
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.08
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.11901
      thumb_abd: -0.0093
      thumb_mcp: 0.9223
      thumb_ip: 0.20528
      thumb_dip: 0.20528
      index_abd: 0.0
      index_mcp: 0.347
      index_pip: 0.43889
      index_dip: 0.43889
      middle_abd: -0.0
      middle_mcp: 0.33536
      middle_pip: 0.52816
      middle_dip: 0.52816
      third_abd: -0.0
      third_mcp: 0.331
      third_pip: 0.43936
      third_dip: 0.43936
    grc:
      max:
        center:
        - 0.09
        - 0.0
        - 0.155
        edges:
        - 0.13145
        - 0.3
        - 0.3
      min:
        center:
        - 0.09
        - 0.0
        - 0.065
        edges:
        - 0.04121
        - 0.074
        - 0.01
      des:
        center:
        - 0.09
        - 0.0
        - 0.065
        edges:
        - 0.08
        - 0.084
        - 0.08
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.3
  fingertip4-xxlarge:
    kind: fingertip4
    size: xxlarge
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.095
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.07976
      thumb_abd: -0.0072
      thumb_mcp: 1.15358
      thumb_ip: 0.0
      thumb_dip: 0.0
      index_abd: 0.0
      index_mcp: 0.24331
      index_pip: 0.44152
      index_dip: 0.44152
      middle_abd: -0.0
      middle_mcp: 0.24459
      middle_pip: 0.50572
      middle_dip: 0.50572
      third_abd: -0.0
      third_mcp: 0.22921
      third_pip: 0.44163
      third_dip: 0.44163
    grc:
      max:
        center:
        - 0.0925
        - 0.0
        - 0.155
        edges:
        - 0.14262
        - 0.3
        - 0.3
      min:
        center:
        - 0.0925
        - 0.0
        - 0.065
        edges:
        - 0.05755
        - 0.074
        - 0.01
      des:
        center:
        - 0.0925
        - 0.0
        - 0.065
        edges:
        - 0.095
        - 0.084
        - 0.095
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
      thumb_rot: 1.60658
      thumb_abd: -0.11163
      thumb_mcp: -0.2
      thumb_ip: 1.15882
      thumb_dip: 1.15882
      index_abd: 3.0e-05
      index_mcp: 0.42411
      index_pip: 0.83348
      index_dip: 0.83348
      middle_abd: 0.00289
      middle_mcp: 0.45998
      middle_pip: 0.98904
      middle_dip: 0.98904
      third_abd: -0.00069
      third_mcp: 0.38608
      third_pip: 0.83489
      third_dip: 0.83489
    grc:
      max:
        center:
        - 0.066
        - 0.0
        - 0.155
        edges:
        - 0.09977
        - 0.3
        - 0.3
      min:
        center:
        - 0.066
        - 0.0
        - 0.031
        edges:
        - 0.023
        - 0.074
        - 0.01
      des:
        center:
        - 0.066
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
      thumb_rot: 1.6106
      thumb_abd: -0.28694
      thumb_mcp: -0.2
      thumb_ip: 1.19431
      thumb_dip: 1.19431
      index_abd: -0.00021
      index_mcp: 0.44498
      index_pip: 0.69638
      index_dip: 0.69638
      middle_abd: 0.00355
      middle_mcp: 0.4908
      middle_pip: 0.82615
      middle_dip: 0.82615
      third_abd: 0.00077
      third_mcp: 0.41064
      third_pip: 0.70139
      third_dip: 0.70139
    grc:
      max:
        center:
        - 0.062
        - 0.0
        - 0.155
        edges:
        - 0.11402
        - 0.3
        - 0.3
      min:
        center:
        - 0.062
        - 0.0
        - 0.0385
        edges:
        - 0.03076
        - 0.074
        - 0.01
      des:
        center:
        - 0.062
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
      thumb_rot: 1.62122
      thumb_abd: -0.49445
      thumb_mcp: -0.2
      thumb_ip: 1.27739
      thumb_dip: 1.27739
      index_abd: -0.00026
      index_mcp: 0.50992
      index_pip: 0.59743
      index_dip: 0.59743
      middle_abd: 0.0017
      middle_mcp: 0.56316
      middle_pip: 0.69976
      middle_dip: 0.69976
      third_abd: 0.00068
      third_mcp: 0.47658
      third_pip: 0.60636
      third_dip: 0.60636
    grc:
      max:
        center:
        - 0.055
        - 0.0
        - 0.155
        edges:
        - 0.12789
        - 0.3
        - 0.3
      min:
        center:
        - 0.055
        - 0.0
        - 0.046
        edges:
        - 0.04698
        - 0.074
        - 0.01
      des:
        center:
        - 0.055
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
  envelope3-small:
    kind: envelope3
    size: small
    fingers:
    - thumb
    - index
    - middle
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
    posture:
      thumb_rot: 1.60691
      thumb_abd: -0.0853
      thumb_mcp: -0.2
      thumb_ip: 1.10475
      thumb_dip: 1.10475
      index_abd: 0.00061
      index_mcp: 0.37476
      index_pip: 0.81119
      index_dip: 0.81119
      middle_abd: 0.00384
      middle_mcp: 0.42214
      middle_pip: 0.9652
      middle_dip: 0.9652
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.069
        - 0.0
        - 0.155
        edges:
        - 0.10197
        - 0.3
        - 0.3
      min:
        center:
        - 0.069
        - -0.016
        - 0.031
        edges:
        - 0.02164
        - 0.042
        - 0.01
      des:
        center:
        - 0.069
        - -0.016
        - 0.031
        edges:
        - 0.05
        - 0.052
        - 0.05
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.2
    - 1.07
  envelope3-mid:
    kind: envelope3
    size: mid
    fingers:
    - thumb
    - index
    - middle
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
    posture:
      thumb_rot: 1.60629
      thumb_abd: -0.25577
      thumb_mcp: -0.2
      thumb_ip: 1.145
      thumb_dip: 1.145
      index_abd: 0.00089
      index_mcp: 0.39976
      index_pip: 0.68224
      index_dip: 0.68224
      middle_abd: 0.00311
      middle_mcp: 0.45158
      middle_pip: 0.80912
      middle_dip: 0.80912
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.065
        - 0.0
        - 0.155
        edges:
        - 0.11468
        - 0.3
        - 0.3
      min:
        center:
        - 0.065
        - -0.016
        - 0.0385
        edges:
        - 0.02983
        - 0.042
        - 0.01
      des:
        center:
        - 0.065
        - -0.016
        - 0.0385
        edges:
        - 0.065
        - 0.052
        - 0.065
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.2
    - 1.07
  envelope3-large:
    kind: envelope3
    size: large
    fingers:
    - thumb
    - index
    - middle
    diameter: 0.08
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_ip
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
    posture:
      thumb_rot: 1.61992
      thumb_abd: -0.44707
      thumb_mcp: -0.2
      thumb_ip: 1.2067
      thumb_dip: 1.2067
      index_abd: 0.00052
      index_mcp: 0.45085
      index_pip: 0.58904
      index_dip: 0.58904
      middle_abd: 0.00017
      middle_mcp: 0.50233
      middle_pip: 0.69332
      middle_dip: 0.69332
      third_abd: 0.0
      third_mcp: 0.0
      third_pip: 0.0
      third_dip: 0.0
    grc:
      max:
        center:
        - 0.059
        - 0.0
        - 0.155
        edges:
        - 0.126
        - 0.3
        - 0.3
      min:
        center:
        - 0.059
        - -0.016
        - 0.046
        edges:
        - 0.04975
        - 0.042
        - 0.01
      des:
        center:
        - 0.059
        - -0.016
        - 0.046
        edges:
        - 0.08
        - 0.052
        - 0.08
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.2
    - 1.07
  pinch4-small:
    kind: pinch4
    size: small
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.045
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
      thumb_rot: 1.06058
      thumb_abd: -0.49494
      thumb_mcp: 1.2
      thumb_ip: 0.28196
      thumb_dip: 0.28196
      index_abd: 0.0
      index_mcp: 0.97588
      index_pip: 0.57656
      index_dip: 0.57656
      middle_abd: -0.0
      middle_mcp: 0.85524
      middle_pip: 0.83602
      middle_dip: 0.83602
      third_abd: 0.0
      third_mcp: 0.94151
      third_pip: 0.59305
      third_dip: 0.59305
    grc:
      max:
        center:
        - 0.0375
        - 0.0
        - 0.155
        edges:
        - 0.0768
        - 0.3
        - 0.3
      min:
        center:
        - 0.0375
        - 0.0
        - 0.07
        edges:
        - 0.005
        - 0.074
        - 0.01
      des:
        center:
        - 0.0375
        - 0.0
        - 0.07
        edges:
        - 0.045
        - 0.084
        - 0.04
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.48
  pinch4-mid:
    kind: pinch4
    size: mid
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.06
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.06058
      thumb_abd: -0.49494
      thumb_mcp: 1.2
      thumb_ip: 0.28196
      thumb_dip: 0.28196
      index_abd: 0.0
      index_mcp: 0.86175
      index_pip: 0.47025
      index_dip: 0.47025
      middle_abd: 0.0
      middle_mcp: 0.75127
      middle_pip: 0.72968
      middle_dip: 0.72968
      third_abd: -0.0
      third_mcp: 0.82947
      third_pip: 0.48382
      third_dip: 0.48382
    grc:
      max:
        center:
        - 0.045
        - 0.0
        - 0.155
        edges:
        - 0.08435
        - 0.3
        - 0.3
      min:
        center:
        - 0.045
        - 0.0
        - 0.07
        edges:
        - 0.02751
        - 0.074
        - 0.01
      des:
        center:
        - 0.045
        - 0.0
        - 0.07
        edges:
        - 0.06
        - 0.084
        - 0.04
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.5
  pinch4-large:
    kind: pinch4
    size: large
    fingers:
    - thumb
    - index
    - middle
    - third
    diameter: 0.07
    contacts:
    - finger: thumb
      link: thumb_distal
      joint: thumb_abd
      direction: 1.0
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
      thumb_rot: 1.06058
      thumb_abd: -0.49494
      thumb_mcp: 1.2
      thumb_ip: 0.28196
      thumb_dip: 0.28196
      index_abd: 0.0
      index_mcp: 0.74455
      index_pip: 0.4452
      index_dip: 0.4452
      middle_abd: 0.0
      middle_mcp: 0.71783
      middle_pip: 0.61654
      middle_dip: 0.61654
      third_abd: 0.0
      third_mcp: 0.717
      third_pip: 0.45359
      third_dip: 0.45359
    grc:
      max:
        center:
        - 0.05
        - 0.0
        - 0.155
        edges:
        - 0.09331
        - 0.3
        - 0.3
      min:
        center:
        - 0.05
        - 0.0
        - 0.07
        edges:
        - 0.03658
        - 0.074
        - 0.01
      des:
        center:
        - 0.05
        - 0.0
        - 0.07
        edges:
        - 0.07
        - 0.084
        - 0.04
    approach:
    - 0.0
    - 0.0
    - 1.0
    mass:
    - 0.0
    - 0.5
