name: gen-0142-ahn-suburb
description: generated on ahn-suburb, seed 953160831
area:
  polygon:
  - - -51.345
    - -47.376
  - - -62.266
    - 74.638
  - - 35.345
    - 83.376
  - - 46.266
    - -38.638
uav:
  altitude: 14.618
  clearance: 0.866
  max_altitude: 20.008
grid:
  cell_width: 16.816
  cell_length: 11.825
  sweep_angle: 65.829
frame:
  h_min: 0.0
  h_max: 17.618
extra:
  generator:
    field: ahn-suburb
    seed: 953160831
origin:
  lat: 52.04557495490638
  lon: 4.201383517375339
  alt: 0.0
obstacles:
- type: cylinder
  name: ob0
  x: 21.015
  y: 82.093
  radius: 1.55
  base: 0.0
  top: 17.51
- type: tree
  name: ob1
  x: -19.615
  y: -3.291
  top: 8.989
  trunk_radius: 0.211
  crown_radius: 2.401
  crown_base: 4.493
- type: cylinder
  name: ob2
  x: 19.9
  y: 82.666
  radius: 1.172
  base: 0.0
  top: 9.573
- type: tree
  name: ob3
  x: -55.362
  y: 6.972
  top: 14.367
  trunk_radius: 0.426
  crown_radius: 3.082
  crown_base: 5.4
- type: tree
  name: ob4
  x: 43.608
  y: 46.103
  top: 15.007
  trunk_radius: 0.469
  crown_radius: 2.302
  crown_base: 6.541
- type: plate
  name: ob5
  x: -54.997
  y: -0.54
  width: 3.278
  thickness: 0.349
  yaw: 47.79
  bottom: 3.682
  top: 18.013
  posts:
  - -1.311
  - 1.311
  post_radius: 0.08
- type: plate
  name: ob6
  x: 12.946
  y: 65.113
  width: 2.34
  thickness: 0.174
  yaw: 14.917
  bottom: 11.744
  top: 18.172
  posts:
  - -0.936
  - 0.936
  post_radius: 0.08
- type: box
  name: ob7
  x: 39.618
  y: 76.155
  length: 18.404
  width: 16.734
  yaw: 72.854
  base: 0.0
  top: 39.335
- type: plate
  name: ob8
  x: -15.794
  y: -44.194
  width: 2.907
  thickness: 0.36
  yaw: 64.223
  bottom: 13.044
  top: 17.998
  posts:
  - -1.163
  - 1.163
  post_radius: 0.08
- type: box
  name: ob9
  x: -7.692
  y: -15.122
  length: 23.924
  width: 7.359
  yaw: 65.829
  base: 0.0
  top: 2.669
