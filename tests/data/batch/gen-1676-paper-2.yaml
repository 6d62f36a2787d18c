name: gen-1676-paper-2
description: generated on paper-2, seed 2287983377
area:
  polygon:
  - - -44.237
    - 44.766
  - - 49.408
    - 101.958
  - - 139.183
    - -24.04
  - - 96.029
    - -51.54
  - - 84.236
    - -39.843
  - - 3.229
    - -91.58
  - - -47.91
    - -59.914
  - - -64.887
    - -67.215
  - - -147.439
    - -13.13
  - - -108.244
    - 30.571
  - - -60.188
    - 70.481
uav:
  altitude: 12.933
  clearance: 0.757
  max_altitude: 31.568
grid:
  cell_width: 17.205
  cell_length: 16.599
  sweep_angle: 162.694
frame:
  h_min: 0.0
  h_max: 15.933
extra:
  generator:
    field: paper-2
    seed: 2287983377
no_fly_zones:
- polygon:
  - - -67.16
    - 24.191
  - - -89.837
    - 24.867
  - - -90.267
    - 10.411
  - - -67.59
    - 9.735
origin:
  lat: 43.715722682314244
  lon: 10.462221739224375
  alt: 7.158435
obstacles:
- type: palm
  name: ob0
  x: 14.159
  y: 76.899
  top: 2.184
  trunk_radius: 0.319
  crown_radius: 2.557
  crown_base: 1.595
- type: plate
  name: ob1
  x: -92.612
  y: 8.691
  width: 3.267
  thickness: 0.326
  yaw: 57.66
  bottom: 4.91
  top: 12.335
- type: box
  name: ob2
  x: -143.348
  y: -14.218
  length: 5.487
  width: 11.459
  yaw: 127.376
  base: 0.0
  top: 34.515
- type: tree
  name: ob3
  x: -143.109
  y: -17.186
  top: 1.868
  trunk_radius: 0.216
  crown_radius: 2.027
  crown_base: 0.485
- type: tree
  name: ob4
  x: 70.675
  y: 72.11
  top: 50.616
  trunk_radius: 0.272
  crown_radius: 4.068
  crown_base: 24.038
- type: plate
  name: ob5
  x: -131.983
  y: -29.438
  width: 7.348
  thickness: 0.39
  yaw: 19.594
  bottom: 29.9
  top: 38.158
  posts:
  - -2.939
  - 2.939
  post_radius: 0.08
- type: palm
  name: ob6
  x: 102.83
  y: -57.013
  top: 13.321
  trunk_radius: 0.171
  crown_radius: 3.141
  crown_base: 3.788
- type: box
  name: ob7
  x: -18.615
  y: -84.087
  length: 66.229
  width: 3.067
  yaw: 162.694
  base: 0.0
  top: 50.175
- type: cylinder
  name: ob8
  x: -93.669
  y: 50.62
  radius: 0.597
  base: 0.0
  top: 14.059
- type: plate
  name: ob9
  x: 71.01
  y: 74.571
  width: 5.354
  thickness: 0.104
  yaw: 50.686
  bottom: 5.94
  top: 7.511
  posts:
  - -2.142
  - 2.142
  post_radius: 0.08
- type: cylinder
  name: ob10
  x: -142.66
  y: -16.261
  radius: 1.751
  base: 0.0
  top: 21.701
- type: palm
  name: ob11
  x: 9.266
  y: 2.41
  top: 50.104
  trunk_radius: 0.387
  crown_radius: 2.714
  crown_base: 17.857
- type: plate
  name: ob12
  x: -95.182
  y: 48.357
  width: 5.795
  thickness: 0.265
  yaw: 93.692
  bottom: 11.417
  top: 21.882
  posts:
  - -2.318
  - 2.318
  post_radius: 0.08
