name: gen-0108-demo
description: generated on demo, seed 3687718144
area:
  polygon:
  - - 107.849
    - 31.081
  - - 33.24
    - 2.962
  - - 12.151
    - 58.919
  - - 86.76
    - 87.038
uav:
  altitude: 10.55
  clearance: 0.85
  max_altitude: 35.363
grid:
  cell_width: 24.194
  cell_length: 15.958
  sweep_angle: 113.719
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: demo
    seed: 3687718144
no_fly_zones:
- polygon:
  - - 40.243
    - 40.575
  - - 42.374
    - 44.589
  - - 36.678
    - 47.614
  - - 34.546
    - 43.6
- polygon:
  - - 80.826
    - 46.092
  - - 78.15
    - 48.713
  - - 71.689
    - 42.114
  - - 74.365
    - 39.494
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: box
  name: ob0
  x: 54.029
  y: 68.441
  length: 3.579
  width: 3.192
  yaw: 70.706
  base: 0.0
  top: 45.37
- type: palm
  name: ob1
  x: 48.612
  y: 13.769
  top: 4.048
  trunk_radius: 0.371
  crown_radius: 3.024
  crown_base: 3.091
- type: cylinder
  name: ob2
  x: 59.366
  y: 66.963
  radius: 0.383
  base: 0.0
  top: 49.021
- type: tree
  name: ob3
  x: 13.596
  y: 9.559
  top: 11.708
  trunk_radius: 0.452
  crown_radius: 1.523
  crown_base: 8.124
- type: cylinder
  name: ob4
  x: 21.862
  y: 54.308
  radius: 0.279
  base: 0.0
  top: 48.501
- type: box
  name: ob5
  x: 86.866
  y: 56.723
  length: 30.313
  width: 4.667
  yaw: 113.719
  base: 0.0
  top: 19.162
- type: box
  name: ob6
  x: 73.208
  y: 35.482
  length: 11.647
  width: 19.936
  yaw: 5.327
  base: 0.0
  top: 44.449
- type: plate
  name: ob7
  x: 58.937
  y: 76.552
  width: 6.612
  thickness: 0.353
  yaw: 75.201
  bottom: 1.79
  top: 12.899
  posts:
  - -2.645
  - 2.645
  post_radius: 0.08
- type: tree
  name: ob8
  x: 44.029
  y: 11.756
  top: 49.785
  trunk_radius: 0.296
  crown_radius: 4.048
  crown_base: 29.927
- type: box
  name: ob9
  x: 77.238
  y: 78.638
  length: 46.791
  width: 9.29
  yaw: 113.719
  base: 0.0
  top: 24.898
- type: palm
  name: ob10
  x: 66.163
  y: 73.772
  top: 13.286
  trunk_radius: 0.404
  crown_radius: 3.321
  crown_base: 7.998
- type: tree
  name: ob11
  x: 48.515
  y: 38.848
  top: 2.016
  trunk_radius: 0.373
  crown_radius: 2.689
  crown_base: 1.396
- type: box
  name: ob12
  x: 65.491
  y: 60.178
  length: 3.104
  width: 8.146
  yaw: 80.623
  base: 0.0
  top: 1.95
