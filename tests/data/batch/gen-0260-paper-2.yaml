name: gen-0260-paper-2
description: generated on paper-2, seed 1853427351
area:
  polygon:
  - - -61.437
    - -14.013
  - - -60.677
    - 95.85
  - - 93.912
    - 105.739
  - - 94.535
    - 54.507
  - - 78.359
    - 50.646
  - - 79.627
    - -45.586
  - - 25.693
    - -72.386
  - - 22.945
    - -90.684
  - - -66.643
    - -132.381
  - - -83.14
    - -75.966
  - - -91.736
    - -14.014
uav:
  altitude: 11.499
  clearance: 0.523
  max_altitude: 34.04
grid:
  cell_width: 15.208
  cell_length: 17.332
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  egcpp_node_budget: 20000
  generator:
    field: paper-2
    seed: 1853427351
no_fly_zones:
- polygon:
  - - 11.568
    - -51.538
  - - 33.368
    - -46.018
  - - 26.228
    - -17.821
  - - 4.428
    - -23.341
origin:
  lat: 43.715722682314244
  lon: 10.462221739224375
  alt: 7.158435
obstacles:
- type: box
  name: ob0
  x: -24.247
  y: -103.618
  length: 13.769
  width: 11.847
  yaw: 137.185
  base: 0.0
  top: 43.361
- type: cylinder
  name: ob1
  x: -68.593
  y: -13.956
  radius: 1.689
  base: 0.0
  top: 2.691
- type: tree
  name: ob2
  x: 73.095
  y: -45.289
  top: 24.121
  trunk_radius: 0.412
  crown_radius: 1.816
  crown_base: 13.441
- type: palm
  name: ob3
  x: -68.558
  y: -19.615
  top: 50.136
  trunk_radius: 0.156
  crown_radius: 3.351
  crown_base: 35.513
- type: plate
  name: ob4
  x: -64.543
  y: -22.537
  width: 5.11
  thickness: 0.273
  yaw: 167.327
  bottom: 5.888
  top: 7.244
  posts:
  - -2.044
  - 2.044
  post_radius: 0.08
- type: plate
  name: ob5
  x: 94.031
  y: 95.991
  width: 3.629
  thickness: 0.134
  yaw: 71.626
  bottom: 6.857
  top: 10.475
  posts:
  - -1.452
  - 1.452
  post_radius: 0.08
- type: tree
  name: ob6
  x: -68.623
  y: -19.664
  top: 8.094
  trunk_radius: 0.473
  crown_radius: 3.885
  crown_base: 6.092
- type: palm
  name: ob7
  x: -65.381
  y: -131.794
  top: 32.724
  trunk_radius: 0.444
  crown_radius: 2.369
  crown_base: 25.591
- type: tree
  name: ob8
  x: -64.791
  y: -19.277
  top: 4.146
  trunk_radius: 0.226
  crown_radius: 2.939
  crown_base: 1.157
- type: box
  name: ob9
  x: -57.569
  y: -27.596
  length: 35.932
  width: 6.149
  yaw: 93.66
  base: 0.0
  top: 7.726
- type: box
  name: ob10
  x: 20.023
  y: -40.953
  length: 12.588
  width: 6.847
  yaw: 118.382
  base: 0.0
  top: 50.893
- type: box
  name: ob11
  x: 32.459
  y: -47.252
  length: 8.159
  width: 16.502
  yaw: 144.063
  base: 0.0
  top: 12.599
- type: cylinder
  name: ob12
  x: 25.957
  y: -16.822
  radius: 1.504
  base: 0.0
  top: 10.876
- type: tree
  name: ob13
  x: -45.618
  y: 103.424
  top: 26.418
  trunk_radius: 0.448
  crown_radius: 1.633
  crown_base: 9.288
- type: plate
  name: ob14
  x: -75.355
  y: -106.887
  width: 6.367
  thickness: 0.344
  yaw: 41.547
  bottom: 1.758
  top: 15.006
