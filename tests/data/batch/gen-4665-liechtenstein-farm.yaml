name: gen-4665-liechtenstein-farm
description: generated on liechtenstein-farm, seed 4238136280
area:
  polygon:
  - - -16.432
    - 65.384
  - - 22.628
    - 192.046
  - - 176.432
    - 144.616
  - - 137.372
    - 17.954
uav:
  altitude: 9.923
  clearance: 0.661
  max_altitude: 27.167
grid:
  cell_width: 21.844
  cell_length: 19.956
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: liechtenstein-farm
    seed: 4238136280
no_fly_zones:
- polygon:
  - - 52.29
    - 102.381
  - - 61.799
    - 122.883
  - - 40.091
    - 132.951
  - - 30.582
    - 112.45
origin:
  lat: 47.1735
  lon: 9.4905
  alt: 452.0
obstacles:
- type: palm
  name: ob0
  x: 104.475
  y: 37.757
  top: 19.308
  trunk_radius: 0.145
  crown_radius: 3.626
  crown_base: 8.884
- type: box
  name: ob1
  x: -4.802
  y: 103.098
  length: 8.618
  width: 4.081
  yaw: 15.795
  base: 0.0
  top: 3.526
- type: palm
  name: ob2
  x: -6.995
  y: 116.304
  top: 42.7
  trunk_radius: 0.467
  crown_radius: 2.012
  crown_base: 13.015
- type: cylinder
  name: ob3
  x: 100.978
  y: 44.751
  radius: 1.446
  base: 0.0
  top: 16.092
- type: plate
  name: ob4
  x: 78.47
  y: 46.688
  width: 3.831
  thickness: 0.317
  yaw: 55.306
  bottom: 11.18
  top: 25.625
  posts:
  - -1.532
  - 1.532
  post_radius: 0.08
- type: box
  name: ob5
  x: 83.818
  y: 47.451
  length: 39.142
  width: 5.965
  yaw: 162.861
  base: 0.0
  top: 6.403
- type: plate
  name: ob6
  x: 91.975
  y: 156.452
  width: 3.291
  thickness: 0.343
  yaw: 179.912
  bottom: 20.337
  top: 25.555
- type: tree
  name: ob7
  x: 132.059
  y: 34.585
  top: 9.031
  trunk_radius: 0.45
  crown_radius: 1.831
  crown_base: 5.88
- type: palm
  name: ob8
  x: 104.006
  y: 93.763
  top: 21.074
  trunk_radius: 0.239
  crown_radius: 2.267
  crown_base: 14.259
- type: plate
  name: ob9
  x: 95.834
  y: 84.087
  width: 2.019
  thickness: 0.197
  yaw: 123.301
  bottom: 11.98
  top: 21.014
- type: palm
  name: ob10
  x: 37.709
  y: 56.895
  top: 33.202
  trunk_radius: 0.334
  crown_radius: 1.921
  crown_base: 23.128
- type: cylinder
  name: ob11
  x: 37.943
  y: 133.363
  radius: 1.751
  base: 0.0
  top: 33.76
- type: cylinder
  name: ob12
  x: 163.81
  y: 119.303
  radius: 0.774
  base: 0.0
  top: 11.812
- type: cylinder
  name: ob13
  x: 31.008
  y: 180.938
  radius: 1.775
  base: 0.0
  top: 6.256
