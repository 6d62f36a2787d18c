name: gen-1041-liechtenstein-farm
description: generated on liechtenstein-farm, seed 1905547824
area:
  polygon:
  - - 11.545
    - 64.274
  - - 26.904
    - 164.375
  - - 148.455
    - 145.726
  - - 133.096
    - 45.625
uav:
  altitude: 8.378
  clearance: 0.877
  max_altitude: 18.924
grid:
  cell_width: 11.423
  cell_length: 12.812
  sweep_angle: 99.222
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: liechtenstein-farm
    seed: 1905547824
no_fly_zones:
- polygon:
  - - 72.863
    - 122.818
  - - 73.876
    - 143.265
  - - 58.002
    - 144.051
  - - 56.99
    - 123.604
- polygon:
  - - 110.437
    - 123.983
  - - 131.029
    - 124.657
  - - 130.757
    - 132.965
  - - 110.165
    - 132.29
origin:
  lat: 47.1735
  lon: 9.4905
  alt: 452.0
obstacles:
- type: palm
  name: ob0
  x: 22.217
  y: 133.83
  top: 2.193
  trunk_radius: 0.499
  crown_radius: 1.746
  crown_base: 1.664
- type: plate
  name: ob1
  x: 29.583
  y: 165.106
  width: 2.078
  thickness: 0.171
  yaw: 101.334
  bottom: 5.057
  top: 7.031
- type: box
  name: ob2
  x: 64.957
  y: 125.42
  length: 50.152
  width: 7.072
  yaw: 99.222
  base: 0.0
  top: 37.873
- type: plate
  name: ob3
  x: 80.091
  y: 100.811
  width: 2.865
  thickness: 0.398
  yaw: 48.81
  bottom: 5.032
  top: 9.268
  posts:
  - -1.146
  - 1.146
  post_radius: 0.08
- type: box
  name: ob4
  x: 62.948
  y: 81.491
  length: 2.375
  width: 11.681
  yaw: 31.849
  base: 0.0
  top: 9.532
- type: palm
  name: ob5
  x: 108.84
  y: 79.949
  top: 7.398
  trunk_radius: 0.47
  crown_radius: 1.395
  crown_base: 2.387
- type: plate
  name: ob6
  x: 56.73
  y: 124.644
  width: 3.766
  thickness: 0.139
  yaw: 139.835
  bottom: 13.705
  top: 19.595
  posts:
  - -1.506
  - 1.506
  post_radius: 0.08
- type: palm
  name: ob7
  x: 147.905
  y: 147.773
  top: 7.224
  trunk_radius: 0.441
  crown_radius: 2.724
  crown_base: 3.982
- type: palm
  name: ob8
  x: 29.167
  y: 163.569
  top: 10.557
  trunk_radius: 0.108
  crown_radius: 3.011
  crown_base: 5.091
- type: tree
  name: ob9
  x: 21.926
  y: 163.863
  top: 7.006
  trunk_radius: 0.132
  crown_radius: 2.843
  crown_base: 5.414
- type: palm
  name: ob10
  x: 63.254
  y: 81.436
  top: 9.741
  trunk_radius: 0.484
  crown_radius: 2.38
  crown_base: 7.203
- type: box
  name: ob11
  x: 48.566
  y: 83.82
  length: 51.556
  width: 3.217
  yaw: 99.222
  base: 0.0
  top: 9.309
- type: cylinder
  name: ob12
  x: 25.954
  y: 164.517
  radius: 1.823
  base: 0.0
  top: 7.727
