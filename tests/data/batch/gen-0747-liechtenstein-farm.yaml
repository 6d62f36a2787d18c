name: gen-0747-liechtenstein-farm
description: generated on liechtenstein-farm, seed 2929757779
area:
  polygon:
  - - 132.324
    - 20.475
  - - 7.077
    - 37.439
  - - 27.676
    - 189.525
  - - 152.923
    - 172.561
uav:
  altitude: 12.155
  clearance: 0.451
  max_altitude: 21.427
grid:
  cell_width: 21.305
  cell_length: 18.38
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.155
extra:
  generator:
    field: liechtenstein-farm
    seed: 2929757779
origin:
  lat: 47.1735
  lon: 9.4905
  alt: 452.0
obstacles:
- type: tree
  name: ob0
  x: 126.011
  y: 187.412
  top: 26.994
  trunk_radius: 0.435
  crown_radius: 2.851
  crown_base: 14.019
- type: box
  name: ob1
  x: 70.815
  y: 94.924
  length: 3.292
  width: 8.992
  yaw: 64.552
  base: 0.0
  top: 13.224
- type: tree
  name: ob2
  x: 144.994
  y: 182.093
  top: 14.376
  trunk_radius: 0.196
  crown_radius: 4.617
  crown_base: 3.999
- type: box
  name: ob3
  x: 124.091
  y: 197.794
  length: 53.977
  width: 8.182
  yaw: 82.287
  base: 0.0
  top: 19.725
- type: plate
  name: ob4
  x: 132.181
  y: 178.151
  width: 3.251
  thickness: 0.304
  yaw: 166.858
  bottom: 2.377
  top: 4.274
  posts:
  - -1.3
  - 1.3
  post_radius: 0.08
- type: cylinder
  name: ob5
  x: 128.136
  y: 180.0
  radius: 1.26
  base: 0.0
  top: 13.535
- type: cylinder
  name: ob6
  x: 132.121
  y: 178.137
  radius: 1.81
  base: 0.0
  top: 12.915
- type: tree
  name: ob7
  x: 122.93
  y: 199.193
  top: 16.133
  trunk_radius: 0.289
  crown_radius: 2.771
  crown_base: 7.767
- type: box
  name: ob8
  x: 59.521
  y: 197.266
  length: 38.72
  width: 7.86
  yaw: 82.287
  base: 0.0
  top: 17.862
- type: box
  name: ob9
  x: 71.235
  y: 95.244
  length: 11.635
  width: 8.655
  yaw: 172.067
  base: 0.0
  top: 40.667
