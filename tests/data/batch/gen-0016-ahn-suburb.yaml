name: gen-0016-ahn-suburb
description: generated on ahn-suburb, seed 1712073810
area:
  polygon:
  - - -20.399
    - 57.77
  - - 33.522
    - 21.367
  - - 4.399
    - -21.77
  - - -49.522
    - 14.633
uav:
  altitude: 12.382
  clearance: 0.831
  max_altitude: 33.237
grid:
  cell_width: 15.542
  cell_length: 10.333
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.382
extra:
  generator:
    field: ahn-suburb
    seed: 1712073810
no_fly_zones:
- polygon:
  - - -20.813
    - 26.894
  - - -16.63
    - 27.578
  - - -18.197
    - 37.165
  - - -22.38
    - 36.481
origin:
  lat: 52.04557495490638
  lon: 4.201383517375339
  alt: 0.0
obstacles:
- type: box
  name: ob0
  x: -14.043
  y: -12.154
  length: 42.543
  width: 3.629
  yaw: 145.976
  base: 0.0
  top: 16.822
- type: box
  name: ob1
  x: -17.268
  y: -13.801
  length: 13.092
  width: 17.323
  yaw: 19.696
  base: 0.0
  top: 8.469
- type: box
  name: ob2
  x: -19.309
  y: -11.175
  length: 11.885
  width: 6.866
  yaw: 155.379
  base: 0.0
  top: 30.196
- type: tree
  name: ob3
  x: -26.995
  y: -11.134
  top: 28.489
  trunk_radius: 0.454
  crown_radius: 2.697
  crown_base: 10.203
- type: plate
  name: ob4
  x: 8.693
  y: 34.862
  width: 6.934
  thickness: 0.384
  yaw: 138.46
  bottom: 7.341
  top: 8.666
- type: palm
  name: ob5
  x: 7.471
  y: 30.928
  top: 11.179
  trunk_radius: 0.463
  crown_radius: 1.086
  crown_base: 6.866
- type: tree
  name: ob6
  x: 7.042
  y: -8.622
  top: 11.782
  trunk_radius: 0.476
  crown_radius: 2.204
  crown_base: 2.42
- type: tree
  name: ob7
  x: -4.261
  y: -0.324
  top: 40.636
  trunk_radius: 0.214
  crown_radius: 1.49
  crown_base: 15.582
- type: box
  name: ob8
  x: -22.475
  y: 12.291
  length: 42.236
  width: 6.781
  yaw: 145.976
  base: 0.0
  top: 16.517
- type: tree
  name: ob9
  x: -34.763
  y: 39.666
  top: 6.898
  trunk_radius: 0.467
  crown_radius: 4.246
  crown_base: 1.85
- type: box
  name: ob10
  x: 7.631
  y: 10.718
  length: 29.561
  width: 5.131
  yaw: 145.976
  base: 0.0
  top: 27.792
