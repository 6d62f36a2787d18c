name: gen-0216-demo
description: generated on demo, seed 1666858212
area:
  polygon:
  - - 70.005
    - 109.951
  - - 119.552
    - 17.208
  - - 49.995
    - -19.951
  - - 0.448
    - 72.792
uav:
  altitude: 11.447
  clearance: 0.452
  max_altitude: 17.928
grid:
  cell_width: 13.239
  cell_length: 19.08
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: demo
    seed: 1666858212
no_fly_zones:
- polygon:
  - - 65.329
    - 0.509
  - - 74.486
    - 4.156
  - - 68.577
    - 18.992
  - - 59.42
    - 15.344
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: palm
  name: ob0
  x: 35.072
  y: 91.052
  top: 34.914
  trunk_radius: 0.211
  crown_radius: 2.187
  crown_base: 26.47
- type: box
  name: ob1
  x: 109.9
  y: 12.052
  length: 18.743
  width: 11.999
  yaw: 172.98
  base: 0.0
  top: 11.22
- type: tree
  name: ob2
  x: 63.946
  y: -1.683
  top: 3.35
  trunk_radius: 0.438
  crown_radius: 2.538
  crown_base: 1.91
- type: plate
  name: ob3
  x: 35.072
  y: 91.052
  width: 2.69
  thickness: 0.254
  yaw: 72.399
  bottom: 7.539
  top: 11.588
- type: cylinder
  name: ob4
  x: 105.26
  y: 22.328
  radius: 0.305
  base: 0.0
  top: 28.21
- type: box
  name: ob5
  x: 91.703
  y: 13.146
  length: 5.693
  width: 10.147
  yaw: 164.625
  base: 0.0
  top: 16.561
- type: box
  name: ob6
  x: 11.718
  y: 78.575
  length: 19.028
  width: 17.06
  yaw: 133.769
  base: 0.0
  top: 16.592
- type: tree
  name: ob7
  x: 64.592
  y: -4.715
  top: 16.418
  trunk_radius: 0.232
  crown_radius: 3.109
  crown_base: 3.704
- type: palm
  name: ob8
  x: 108.336
  y: 22.032
  top: 13.165
  trunk_radius: 0.248
  crown_radius: 3.188
  crown_base: 6.869
- type: tree
  name: ob9
  x: 114.089
  y: 13.987
  top: 15.498
  trunk_radius: 0.101
  crown_radius: 2.907
  crown_base: 9.037
- type: box
  name: ob10
  x: 36.257
  y: 72.628
  length: 16.204
  width: 15.23
  yaw: 1.943
  base: 0.0
  top: 14.977
