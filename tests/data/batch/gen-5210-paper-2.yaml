name: gen-5210-paper-2
description: generated on paper-2, seed 2349108587
area:
  polygon:
  - - -19.444
    - -51.368
  - - -98.855
    - 2.15
  - - -31.506
    - 119.172
  - - 5.996
    - 94.925
  - - 1.001
    - 81.317
  - - 71.491
    - 35.844
  - - 64.95
    - -16.241
  - - 76.912
    - -27.058
  - - 63.999
    - -112.214
  - - 15.08
    - -96.996
  - - -34.051
    - -73.37
uav:
  altitude: 8.365
  clearance: 0.799
  max_altitude: 28.216
grid:
  cell_width: 16.413
  cell_length: 12.956
  sweep_angle: auto
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-2
    seed: 2349108587
origin:
  lat: 43.715722682314244
  lon: 10.462221739224375
  alt: 7.158435
obstacles:
- type: cylinder
  name: ob0
  x: -69.1
  y: -16.388
  radius: 0.957
  base: 0.0
  top: 26.933
- type: cylinder
  name: ob1
  x: -80.099
  y: -17.433
  radius: 0.183
  base: 0.0
  top: 23.051
- type: plate
  name: ob2
  x: -54.02
  y: -28.066
  width: 3.572
  thickness: 0.277
  yaw: 12.618
  bottom: 2.2
  top: 8.959
  posts:
  - -1.429
  - 1.429
  post_radius: 0.08
- type: plate
  name: ob3
  x: -75.044
  y: -12.596
  width: 5.305
  thickness: 0.101
  yaw: 62.878
  bottom: 1.26
  top: 9.531
- type: plate
  name: ob4
  x: -47.284
  y: -32.605
  width: 5.64
  thickness: 0.358
  yaw: 90.483
  bottom: 0.76
  top: 2.269
- type: tree
  name: ob5
  x: -78.793
  y: -14.679
  top: 18.177
  trunk_radius: 0.108
  crown_radius: 2.963
  crown_base: 13.206
- type: cylinder
  name: ob6
  x: 9.809
  y: -75.309
  radius: 1.389
  base: 0.0
  top: 37.274
- type: box
  name: ob7
  x: -21.232
  y: 113.308
  length: 50.303
  width: 6.481
  yaw: 80.0
  base: 0.0
  top: 10.638
- type: tree
  name: ob8
  x: 22.124
  y: 72.774
  top: 4.427
  trunk_radius: 0.373
  crown_radius: 3.954
  crown_base: 2.274
