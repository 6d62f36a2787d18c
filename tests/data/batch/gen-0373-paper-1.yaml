name: gen-0373-paper-1
description: generated on paper-1, seed 3680594005
area:
  polygon:
  - - 93.472
    - -28.755
  - - 76.025
    - -30.826
  - - 74.595
    - -18.788
  - - 57.148
    - -20.859
  - - 52.86
    - 15.257
  - - 17.966
    - 11.114
  - - 16.537
    - 23.152
  - - -0.911
    - 21.081
  - - -2.34
    - 33.12
  - - -19.787
    - 31.048
  - - -25.504
    - 79.203
  - - 79.179
    - 91.631
uav:
  altitude: 12.353
  clearance: 0.473
  max_altitude: 29.271
grid:
  cell_width: 10.782
  cell_length: 16.863
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.353
extra:
  generator:
    field: paper-1
    seed: 3680594005
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: plate
  name: ob0
  x: 34.0
  y: 75.339
  width: 7.637
  thickness: 0.293
  yaw: 89.191
  bottom: 2.172
  top: 5.836
  posts:
  - -3.055
  - 3.055
  post_radius: 0.08
- type: palm
  name: ob1
  x: 39.372
  y: 12.302
  top: 3.91
  trunk_radius: 0.385
  crown_radius: 1.663
  crown_base: 2.53
- type: plate
  name: ob2
  x: 71.932
  y: 40.429
  width: 2.854
  thickness: 0.244
  yaw: 93.486
  bottom: 11.424
  top: 13.642
  posts:
  - -1.142
  - 1.142
  post_radius: 0.08
- type: palm
  name: ob3
  x: 40.036
  y: 7.355
  top: 2.093
  trunk_radius: 0.419
  crown_radius: 2.351
  crown_base: 1.353
- type: palm
  name: ob4
  x: -20.524
  y: 91.188
  top: 20.408
  trunk_radius: 0.331
  crown_radius: 2.829
  crown_base: 7.401
- type: palm
  name: ob5
  x: 60.055
  y: 94.638
  top: 12.908
  trunk_radius: 0.2
  crown_radius: 1.866
  crown_base: 6.975
- type: box
  name: ob6
  x: 38.333
  y: 24.134
  length: 51.757
  width: 3.302
  yaw: 96.771
  base: 0.0
  top: 1.599
