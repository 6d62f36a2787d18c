name: gen-2532-demo
description: generated on demo, seed 122773311
area:
  polygon:
  - - 80.086
    - 98.428
  - - 105.667
    - 10.757
  - - 39.914
    - -8.428
  - - 14.333
    - 79.243
uav:
  altitude: 11.798
  clearance: 0.839
  max_altitude: 21.174
grid:
  cell_width: 18.574
  cell_length: 17.61
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: demo
    seed: 122773311
no_fly_zones:
- polygon:
  - - 72.046
    - 13.389
  - - 83.854
    - 20.449
  - - 79.905
    - 27.054
  - - 68.097
    - 19.993
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: palm
  name: ob0
  x: 16.203
  y: 85.547
  top: 15.342
  trunk_radius: 0.48
  crown_radius: 3.963
  crown_base: 9.659
- type: box
  name: ob1
  x: 69.056
  y: 36.763
  length: 71.722
  width: 6.031
  yaw: 106.266
  base: 0.0
  top: 15.71
- type: cylinder
  name: ob2
  x: 14.03
  y: 84.913
  radius: 0.121
  base: 0.0
  top: 7.658
- type: plate
  name: ob3
  x: 15.039
  y: 85.207
  width: 4.639
  thickness: 0.293
  yaw: 106.725
  bottom: 0.926
  top: 13.326
  posts:
  - -1.856
  - 1.856
  post_radius: 0.08
- type: palm
  name: ob4
  x: 55.251
  y: -3.953
  top: 18.561
  trunk_radius: 0.202
  crown_radius: 2.94
  crown_base: 4.671
- type: box
  name: ob5
  x: 46.859
  y: 112.836
  length: 52.35
  width: 7.762
  yaw: 106.266
  base: 0.0
  top: 19.052
- type: box
  name: ob6
  x: 21.89
  y: 81.448
  length: 19.609
  width: 16.787
  yaw: 9.51
  base: 0.0
  top: 13.011
- type: box
  name: ob7
  x: 31.495
  y: 99.181
  length: 33.286
  width: 6.808
  yaw: 106.266
  base: 0.0
  top: 11.023
- type: box
  name: ob8
  x: 13.665
  y: 93.978
  length: 68.609
  width: 9.282
  yaw: 106.266
  base: 0.0
  top: 16.182
- type: plate
  name: ob9
  x: 73.781
  y: 24.405
  width: 7.023
  thickness: 0.154
  yaw: 17.139
  bottom: 17.977
  top: 19.696
  posts:
  - -2.809
  - 2.809
  post_radius: 0.08
- type: plate
  name: ob10
  x: 8.983
  y: 83.44
  width: 4.294
  thickness: 0.116
  yaw: 88.159
  bottom: 11.534
  top: 13.549
  posts:
  - -1.718
  - 1.718
  post_radius: 0.08
- type: box
  name: ob11
  x: 73.897
  y: 2.872
  length: 5.106
  width: 6.248
  yaw: 174.788
  base: 0.0
  top: 7.263
