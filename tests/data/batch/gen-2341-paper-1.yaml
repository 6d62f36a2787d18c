name: gen-2341-paper-1
description: generated on paper-1, seed 3601577311
area:
  polygon:
  - - 61.34
    - 171.281
  - - 81.734
    - 155.113
  - - 70.577
    - 141.041
  - - 90.971
    - 124.873
  - - 57.502
    - 82.659
  - - 98.288
    - 50.321
  - - 87.132
    - 36.25
  - - 107.525
    - 20.081
  - - 96.369
    - 6.01
  - - 116.762
    - -10.159
  - - 72.137
    - -66.444
  - - -50.223
    - 30.567
uav:
  altitude: 10.932
  clearance: 0.695
  max_altitude: 32.172
grid:
  cell_width: 17.759
  cell_length: 15.213
  sweep_angle: 107.973
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-1
    seed: 3601577311
no_fly_zones:
- polygon:
  - - 60.564
    - 129.915
  - - 43.794
    - 138.807
  - - 37.245
    - 126.455
  - - 54.015
    - 117.563
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: tree
  name: ob0
  x: -18.683
  y: 19.371
  top: 15.254
  trunk_radius: 0.131
  crown_radius: 3.129
  crown_base: 4.762
- type: tree
  name: ob1
  x: -19.84
  y: 16.897
  top: 16.725
  trunk_radius: 0.401
  crown_radius: 1.161
  crown_base: 7.564
- type: tree
  name: ob2
  x: -29.163
  y: 17.984
  top: 11.857
  trunk_radius: 0.257
  crown_radius: 1.362
  crown_base: 3.582
- type: tree
  name: ob3
  x: -28.211
  y: 19.31
  top: 6.962
  trunk_radius: 0.218
  crown_radius: 2.641
  crown_base: 4.231
- type: cylinder
  name: ob4
  x: 70.188
  y: 54.363
  radius: 0.695
  base: 0.0
  top: 50.004
- type: tree
  name: ob5
  x: -17.55
  y: 12.979
  top: 11.041
  trunk_radius: 0.421
  crown_radius: 2.523
  crown_base: 5.739
- type: box
  name: ob6
  x: 73.569
  y: 93.955
  length: 61.426
  width: 8.877
  yaw: 107.973
  base: 0.0
  top: 11.922
- type: cylinder
  name: ob7
  x: 15.873
  y: 113.933
  radius: 1.764
  base: 0.0
  top: 4.73
- type: box
  name: ob8
  x: 97.04
  y: 21.602
  length: 61.914
  width: 4.874
  yaw: 107.973
  base: 0.0
  top: 10.959
- type: box
  name: ob9
  x: 96.174
  y: 23.38
  length: 4.279
  width: 10.907
  yaw: 8.887
  base: 0.0
  top: 5.051
- type: tree
  name: ob10
  x: -19.34
  y: 63.816
  top: 21.136
  trunk_radius: 0.443
  crown_radius: 4.407
  crown_base: 7.338
- type: plate
  name: ob11
  x: 57.343
  y: -54.715
  width: 2.018
  thickness: 0.308
  yaw: 56.802
  bottom: 2.564
  top: 4.213
- type: tree
  name: ob12
  x: -19.177
  y: 58.569
  top: 30.395
  trunk_radius: 0.436
  crown_radius: 4.495
  crown_base: 21.263
- type: palm
  name: ob13
  x: 75.933
  y: -57.216
  top: 40.805
  trunk_radius: 0.286
  crown_radius: 2.534
  crown_base: 11.478
- type: box
  name: ob14
  x: 22.891
  y: 77.515
  length: 60.262
  width: 7.359
  yaw: 107.973
  base: 0.0
  top: 48.339
