name: gen-1783-paper-1
description: generated on paper-1, seed 627409078
area:
  polygon:
  - - 140.021
    - -44.989
  - - 115.182
    - -53.534
  - - 109.286
    - -36.396
  - - 84.447
    - -44.941
  - - 66.758
    - 6.474
  - - 17.081
    - -10.617
  - - 11.184
    - 6.522
  - - -13.654
    - -2.024
  - - -19.551
    - 15.115
  - - -44.389
    - 6.569
  - - -67.975
    - 75.124
  - - 81.056
    - 126.397
uav:
  altitude: 8.997
  clearance: 0.624
  max_altitude: 31.443
grid:
  cell_width: 17.133
  cell_length: 13.789
  sweep_angle: 9.67
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-1
    seed: 627409078
no_fly_zones:
- polygon:
  - - 9.913
    - 22.506
  - - 32.251
    - 24.545
  - - 30.366
    - 45.183
  - - 8.028
    - 43.143
- polygon:
  - - -32.997
    - 54.184
  - - -40.004
    - 59.596
  - - -45.453
    - 52.542
  - - -38.446
    - 47.129
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: cylinder
  name: ob0
  x: -52.013
  y: 22.491
  radius: 0.29
  base: 0.0
  top: 1.654
- type: palm
  name: ob1
  x: -46.599
  y: 27.032
  top: 21.164
  trunk_radius: 0.132
  crown_radius: 1.148
  crown_base: 7.108
- type: plate
  name: ob2
  x: 79.55
  y: 125.879
  width: 2.535
  thickness: 0.103
  yaw: 98.519
  bottom: 14.123
  top: 21.527
  posts:
  - -1.014
  - 1.014
  post_radius: 0.08
- type: box
  name: ob3
  x: 76.58
  y: -22.074
  length: 6.997
  width: 19.407
  yaw: 44.227
  base: 0.0
  top: 3.387
- type: box
  name: ob4
  x: -35.503
  y: 7.69
  length: 17.395
  width: 18.421
  yaw: 50.788
  base: 0.0
  top: 7.804
- type: box
  name: ob5
  x: 75.544
  y: -14.103
  length: 13.468
  width: 3.272
  yaw: 108.082
  base: 0.0
  top: 40.271
- type: plate
  name: ob6
  x: 53.326
  y: 98.172
  width: 2.063
  thickness: 0.328
  yaw: 161.128
  bottom: 2.361
  top: 5.252
