name: gen-0085-paper-1
description: generated on paper-1, seed 3647867866
area:
  polygon:
  - - 108.05
    - 64.3
  - - 105.303
    - 50.551
  - - 95.817
    - 52.447
  - - 93.07
    - 38.699
  - - 64.611
    - 44.386
  - - 59.116
    - 16.889
  - - 49.63
    - 18.785
  - - 46.882
    - 5.036
  - - 37.396
    - 6.932
  - - 34.649
    - -6.816
  - - -3.296
    - 0.766
  - - 13.187
    - 83.256
uav:
  altitude: 8.085
  clearance: 0.58
  max_altitude: 24.697
grid:
  cell_width: 14.895
  cell_length: 13.464
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-1
    seed: 3647867866
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: plate
  name: ob0
  x: 47.106
  y: 68.512
  width: 3.712
  thickness: 0.348
  yaw: 84.763
  bottom: 2.99
  top: 4.107
  posts:
  - -1.485
  - 1.485
  post_radius: 0.08
- type: box
  name: ob1
  x: 16.059
  y: 79.953
  length: 2.291
  width: 4.484
  yaw: 97.812
  base: 0.0
  top: 4.997
- type: plate
  name: ob2
  x: 7.303
  y: 27.834
  width: 6.076
  thickness: 0.185
  yaw: 100.597
  bottom: 1.703
  top: 7.561
- type: tree
  name: ob3
  x: 48.769
  y: 53.927
  top: 7.969
  trunk_radius: 0.455
  crown_radius: 1.012
  crown_base: 4.455
- type: box
  name: ob4
  x: 45.023
  y: 23.731
  length: 25.903
  width: 7.478
  yaw: 168.7
  base: 0.0
  top: 1.953
- type: tree
  name: ob5
  x: 6.566
  y: 3.055
  top: 9.566
  trunk_radius: 0.151
  crown_radius: 3.012
  crown_base: 3.538
- type: box
  name: ob6
  x: 47.157
  y: 68.892
  length: 17.207
  width: 17.384
  yaw: 81.465
  base: 0.0
  top: 7.392
- type: tree
  name: ob7
  x: 7.269
  y: 75.287
  top: 3.154
  trunk_radius: 0.179
  crown_radius: 4.932
  crown_base: 2.353
- type: box
  name: ob8
  x: 103.509
  y: 44.097
  length: 8.226
  width: 6.151
  yaw: 99.81
  base: 0.0
  top: 10.722
- type: palm
  name: ob9
  x: 10.001
  y: 4.949
  top: 3.382
  trunk_radius: 0.495
  crown_radius: 1.543
  crown_base: 0.821
- type: box
  name: ob10
  x: -2.646
  y: 25.662
  length: 2.103
  width: 4.207
  yaw: 6.764
  base: 0.0
  top: 42.941
- type: box
  name: ob11
  x: -3.982
  y: 18.979
  length: 9.474
  width: 3.371
  yaw: 36.229
  base: 0.0
  top: 16.351
- type: box
  name: ob12
  x: 45.339
  y: 72.065
  length: 3.981
  width: 10.436
  yaw: 179.782
  base: 0.0
  top: 13.976
- type: box
  name: ob13
  x: 25.983
  y: -2.843
  length: 26.717
  width: 3.754
  yaw: 168.7
  base: 0.0
  top: 15.866
- type: cylinder
  name: ob14
  x: 59.686
  y: 28.396
  radius: 1.745
  base: 0.0
  top: 28.418
