area:
  polygon:
  - - -34.584
    - -11.956
  - - -31.389
    - 50.511
  - - 18.584
    - 47.956
  - - 15.389
    - -14.511
description: generated on ahn-suburb, seed 3010600669
extra:
  generator:
    field: ahn-suburb
    seed: 3010600669
frame:
  h_max: 15.0
  h_min: 0.0
grid:
  cell_length: 19.922
  cell_width: 21.128
  sweep_angle: null
name: gen-5758-ahn-suburb
no_fly_zones:
- polygon:
  - - -16.311
    - 11.473
  - - -21.759
    - 12.194
  - - -22.239
    - 8.563
  - - -16.792
    - 7.842
obstacles:
- base: 0.0
  name: ob0
  radius: 0.691
  top: 16.459
  type: cylinder
  x: -21.008
  y: 10.227
- base: 0.0
  length: 15.474
  name: ob1
  top: 8.153
  type: box
  width: 16.471
  x: -22.926
  y: 12.406
  yaw: 85.004
- bottom: 10.831
  name: ob2
  post_radius: 0.08
  posts:
  - -2.568
  - 2.568
  thickness: 0.385
  top: 23.291
  type: plate
  width: 6.419
  x: -23.427
  y: 8.054
  yaw: 33.933
- bottom: 6.444
  name: ob3
  post_radius: 0.08
  posts:
  - -1.751
  - 1.751
  thickness: 0.268
  top: 11.54
  type: plate
  width: 4.377
  x: -2.15
  y: 56.203
  yaw: 47.767
- base: 0.0
  name: ob4
  radius: 1.484
  top: 5.139
  type: cylinder
  x: -14.769
  y: -8.813
- crown_base: 5.463
  crown_radius: 3.361
  name: ob5
  top: 7.111
  trunk_radius: 0.314
  type: palm
  x: -13.745
  y: 56.796
- base: 0.0
  name: ob6
  radius: 0.345
  top: 1.545
  type: cylinder
  x: -26.303
  y: -2.406
- base: 0.0
  length: 79.103
  name: ob7
  top: 7.972
  type: box
  width: 6.287
  x: 6.874
  y: 25.82
  yaw: 87.072
- base: 0.0
  length: 12.636
  name: ob8
  top: 9.077
  type: box
  width: 8.957
  x: -3.418
  y: 53.676
  yaw: 81.203
- crown_base: 2.872
  crown_radius: 4.539
  name: ob9
  top: 12.224
  trunk_radius: 0.151
  type: tree
  x: 6.376
  y: 60.603
- base: 0.0
  name: ob10
  radius: 0.282
  top: 1.912
  type: cylinder
  x: -22.005
  y: 51.487
- bottom: 2.581
  name: ob11
  post_radius: 0.08
  posts:
  - -0.953
  - 0.953
  thickness: 0.251
  top: 7.961
  type: plate
  width: 2.383
  x: 2.816
  y: -13.868
  yaw: 126.957
- crown_base: 8.999
  crown_radius: 4.016
  name: ob12
  top: 26.105
  trunk_radius: 0.307
  type: tree
  x: -2.15
  y: 56.203
origin:
  alt: 0.0
  lat: 52.04557495490638
  lon: 4.201383517375339
uav:
  altitude: 8.165
  clearance: 0.314
  max_altitude: 17.559
