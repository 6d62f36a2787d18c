name: gen-0790-ahn-suburb
description: generated on ahn-suburb, seed 2422207344
area:
  polygon:
  - - 36.282
    - 23.319
  - - 14.786
    - -40.516
  - - -36.282
    - -23.319
  - - -14.786
    - 40.516
uav:
  altitude: 13.815
  clearance: 0.776
  max_altitude: 28.276
grid:
  cell_width: 19.2
  cell_length: 12.207
  sweep_angle: 87.893
frame:
  h_min: 0.0
  h_max: 16.815
extra:
  generator:
    field: ahn-suburb
    seed: 2422207344
origin:
  lat: 52.045736726221875
  lon: 4.201266913323769
  alt: 0.0
obstacles:
- type: tree
  name: ob0
  x: 31.14
  y: 8.049
  top: 15.992
  trunk_radius: 0.133
  crown_radius: 2.892
  crown_base: 4.45
- type: box
  name: ob1
  x: 6.473
  y: -3.564
  length: 24.372
  width: 4.153
  yaw: 87.893
  base: 0.0
  top: 37.866
- type: plate
  name: ob2
  x: 5.028
  y: -5.864
  width: 5.123
  thickness: 0.391
  yaw: 42.445
  bottom: 5.792
  top: 16.767
  posts:
  - -2.049
  - 2.049
  post_radius: 0.08
- type: palm
  name: ob3
  x: -32.63
  y: -8.233
  top: 42.702
  trunk_radius: 0.408
  crown_radius: 2.675
  crown_base: 9.343
- type: tree
  name: ob4
  x: 15.169
  y: -28.315
  top: 13.172
  trunk_radius: 0.132
  crown_radius: 3.385
  crown_base: 9.028
- type: box
  name: ob5
  x: 11.716
  y: -34.295
  length: 4.627
  width: 12.648
  yaw: 29.72
  base: 0.0
  top: 9.201
- type: palm
  name: ob6
  x: 30.63
  y: 7.379
  top: 23.734
  trunk_radius: 0.12
  crown_radius: 2.173
  crown_base: 5.056
- type: plate
  name: ob7
  x: -31.504
  y: -7.03
  width: 6.337
  thickness: 0.305
  yaw: 176.94
  bottom: 11.033
  top: 41.314
  posts:
  - -2.535
  - 2.535
  post_radius: 0.08
- type: palm
  name: ob8
  x: 15.169
  y: -28.315
  top: 43.569
  trunk_radius: 0.123
  crown_radius: 1.055
  crown_base: 21.3
- type: cylinder
  name: ob9
  x: -48.793
  y: -19.854
  radius: 1.849
  base: 0.0
  top: 14.804
- type: plate
  name: ob10
  x: -11.429
  y: -5.34
  width: 4.037
  thickness: 0.209
  yaw: 86.639
  bottom: 5.511
  top: 36.518
  posts:
  - -1.615
  - 1.615
  post_radius: 0.08
- type: plate
  name: ob11
  x: 12.917
  y: -29.35
  width: 6.771
  thickness: 0.326
  yaw: 40.583
  bottom: 0.687
  top: 8.538
  posts:
  - -2.708
  - 2.708
  post_radius: 0.08
- type: box
  name: ob12
  x: 7.147
  y: 14.734
  length: 35.731
  width: 6.317
  yaw: 87.893
  base: 0.0
  top: 5.296
- type: palm
  name: ob13
  x: -30.155
  y: -5.124
  top: 17.244
  trunk_radius: 0.475
  crown_radius: 1.111
  crown_base: 6.873
- type: tree
  name: ob14
  x: 27.296
  y: 26.345
  top: 13.813
  trunk_radius: 0.242
  crown_radius: 1.039
  crown_base: 9.444
