name: gen-1691-autzen-stadium
description: generated on autzen-stadium, seed 891449937
area:
  polygon:
  - - -24.329
    - -51.853
  - - -46.615
    - 33.281
  - - 24.329
    - 51.853
  - - 46.615
    - -33.281
uav:
  altitude: 14.375
  clearance: 0.517
  max_altitude: 27.218
grid:
  cell_width: 23.94
  cell_length: 11.218
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 17.375
extra:
  generator:
    field: autzen-stadium
    seed: 891449937
no_fly_zones:
- polygon:
  - - 18.179
    - -7.141
  - - 24.734
    - -2.645
  - - 16.627
    - 9.175
  - - 10.072
    - 4.68
obstacles:
- type: plate
  name: ob0
  x: 17.76
  y: 46.135
  width: 5.882
  thickness: 0.241
  yaw: 11.258
  bottom: 19.713
  top: 22.054
  posts:
  - -2.353
  - 2.353
  post_radius: 0.08
- type: box
  name: ob1
  x: 16.57
  y: 34.227
  length: 35.045
  width: 5.256
  yaw: 104.669
  base: 0.0
  top: 3.8
- type: plate
  name: ob2
  x: 24.919
  y: 49.598
  width: 2.402
  thickness: 0.265
  yaw: 177.703
  bottom: 26.426
  top: 40.424
  posts:
  - -0.961
  - 0.961
  post_radius: 0.08
- type: palm
  name: ob3
  x: -1.747
  y: -10.071
  top: 13.096
  trunk_radius: 0.484
  crown_radius: 1.163
  crown_base: 4.636
- type: palm
  name: ob4
  x: 16.04
  y: 7.259
  top: 20.148
  trunk_radius: 0.413
  crown_radius: 2.241
  crown_base: 6.662
- type: box
  name: ob5
  x: -5.17
  y: 22.738
  length: 45.816
  width: 6.519
  yaw: 104.669
  base: 0.0
  top: 24.248
- type: cylinder
  name: ob6
  x: 25.958
  y: 52.173
  radius: 1.711
  base: 0.0
  top: 22.09
- type: plate
  name: ob7
  x: 28.945
  y: 52.877
  width: 3.886
  thickness: 0.113
  yaw: 114.275
  bottom: 1.017
  top: 16.213
- type: tree
  name: ob8
  x: 2.666
  y: -10.481
  top: 36.688
  trunk_radius: 0.456
  crown_radius: 1.075
  crown_base: 27.209
- type: cylinder
  name: ob9
  x: -21.011
  y: 35.986
  radius: 0.131
  base: 0.0
  top: 20.733
- type: box
  name: ob10
  x: 22.035
  y: -33.918
  length: 9.389
  width: 5.041
  yaw: 25.701
  base: 0.0
  top: 6.091
- type: palm
  name: ob11
  x: 27.829
  y: 1.534
  top: 34.995
  trunk_radius: 0.438
  crown_radius: 1.273
  crown_base: 18.617
- type: palm
  name: ob12
  x: 18.177
  y: -0.594
  top: 23.187
  trunk_radius: 0.264
  crown_radius: 2.248
  crown_base: 13.641
- type: box
  name: ob13
  x: -21.227
  y: -10.455
  length: 34.937
  width: 4.117
  yaw: 104.669
  base: 0.0
  top: 15.283
- type: box
  name: ob14
  x: 17.896
  y: -11.335
  length: 17.137
  width: 18.497
  yaw: 114.945
  base: 0.0
  top: 15.455
