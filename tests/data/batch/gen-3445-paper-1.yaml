name: gen-3445-paper-1
description: generated on paper-1, seed 3508736535
area:
  polygon:
  - - 36.987
    - 165.71
  - - 58.809
    - 154.312
  - - 50.944
    - 139.254
  - - 72.766
    - 127.856
  - - 49.171
    - 82.685
  - - 92.815
    - 59.887
  - - 84.95
    - 44.83
  - - 106.771
    - 33.432
  - - 98.906
    - 18.375
  - - 120.728
    - 6.976
  - - 89.268
    - -53.252
  - - -41.663
    - 15.139
uav:
  altitude: 10.777
  clearance: 0.934
  max_altitude: 23.607
grid:
  cell_width: 10.388
  cell_length: 11.959
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-1
    seed: 3508736535
no_fly_zones:
- polygon:
  - - 68.705
    - 49.516
  - - 78.384
    - 49.835
  - - 78.1
    - 58.468
  - - 68.421
    - 58.149
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: cylinder
  name: ob0
  x: -15.261
  y: 8.094
  radius: 0.182
  base: 0.0
  top: 15.169
- type: box
  name: ob1
  x: 106.874
  y: 58.981
  length: 46.877
  width: 8.721
  yaw: 62.42
  base: 0.0
  top: 27.641
- type: cylinder
  name: ob2
  x: -16.321
  y: 7.392
  radius: 1.517
  base: 0.0
  top: 38.054
- type: plate
  name: ob3
  x: 27.584
  y: -14.286
  width: 6.365
  thickness: 0.184
  yaw: 117.255
  bottom: 0.632
  top: 10.358
  posts:
  - -2.546
  - 2.546
  post_radius: 0.08
- type: plate
  name: ob4
  x: 68.268
  y: 60.441
  width: 3.809
  thickness: 0.329
  yaw: 164.735
  bottom: 7.233
  top: 10.101
- type: palm
  name: ob5
  x: 64.222
  y: -33.423
  top: 3.841
  trunk_radius: 0.3
  crown_radius: 1.414
  crown_base: 2.97
- type: cylinder
  name: ob6
  x: 51.752
  y: 44.793
  radius: 1.649
  base: 0.0
  top: 41.211
- type: palm
  name: ob7
  x: 98.667
  y: 56.522
  top: 20.336
  trunk_radius: 0.156
  crown_radius: 3.661
  crown_base: 10.47
- type: palm
  name: ob8
  x: 82.829
  y: -43.143
  top: 12.915
  trunk_radius: 0.129
  crown_radius: 2.014
  crown_base: 6.498
- type: box
  name: ob9
  x: 64.445
  y: 0.191
  length: 49.035
  width: 5.806
  yaw: 62.42
  base: 0.0
  top: 9.696
- type: plate
  name: ob10
  x: -17.369
  y: 8.415
  width: 3.722
  thickness: 0.361
  yaw: 64.367
  bottom: 6.834
  top: 10.31
- type: palm
  name: ob11
  x: 3.548
  y: 105.519
  top: 12.519
  trunk_radius: 0.306
  crown_radius: 3.672
  crown_base: 8.956
- type: cylinder
  name: ob12
  x: 30.621
  y: 3.218
  radius: 1.084
  base: 0.0
  top: 38.784
- type: palm
  name: ob13
  x: 88.546
  y: -49.107
  top: 3.369
  trunk_radius: 0.348
  crown_radius: 3.614
  crown_base: 0.765
- type: palm
  name: ob14
  x: 66.403
  y: 127.343
  top: 12.141
  trunk_radius: 0.442
  crown_radius: 2.726
  crown_base: 3.407
