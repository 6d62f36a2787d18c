name: gen-0007-paper-1
description: generated on paper-1, seed 1857762792
area:
  polygon:
  - - -38.957
    - 112.401
  - - -18.91
    - 119.411
  - - -14.074
    - 105.579
  - - 5.973
    - 112.589
  - - 20.483
    - 71.092
  - - 60.576
    - 85.112
  - - 65.412
    - 71.28
  - - 85.459
    - 78.289
  - - 90.295
    - 64.457
  - - 110.342
    - 71.467
  - - 129.688
    - 16.139
  - - 9.41
    - -25.919
uav:
  altitude: 11.854
  clearance: 0.774
  max_altitude: 36.714
grid:
  cell_width: 24.54
  cell_length: 11.773
  sweep_angle: auto
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-1
    seed: 1857762792
no_fly_zones:
- polygon:
  - - 61.651
    - 67.839
  - - 54.817
    - 77.522
  - - 42.818
    - 69.053
  - - 49.652
    - 59.37
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: palm
  name: ob0
  x: 8.177
  y: 97.944
  top: 31.294
  trunk_radius: 0.211
  crown_radius: 1.52
  crown_base: 21.599
- type: box
  name: ob1
  x: 77.676
  y: 10.265
  length: 33.515
  width: 5.322
  yaw: 20.0
  base: 0.0
  top: 6.547
- type: palm
  name: ob2
  x: 92.743
  y: 54.922
  top: 34.617
  trunk_radius: 0.363
  crown_radius: 2.343
  crown_base: 7.416
- type: tree
  name: ob3
  x: 91.665
  y: 60.314
  top: 31.173
  trunk_radius: 0.149
  crown_radius: 1.952
  crown_base: 17.839
- type: cylinder
  name: ob4
  x: 92.246
  y: 57.271
  radius: 1.72
  base: 0.0
  top: 21.143
- type: palm
  name: ob5
  x: 96.588
  y: 63.534
  top: 33.442
  trunk_radius: 0.454
  crown_radius: 3.03
  crown_base: 13.576
- type: box
  name: ob6
  x: -2.819
  y: 59.313
  length: 35.496
  width: 5.504
  yaw: 20.0
  base: 0.0
  top: 23.25
- type: plate
  name: ob7
  x: -36.369
  y: 111.27
  width: 7.131
  thickness: 0.167
  yaw: 43.565
  bottom: 6.916
  top: 10.87
  posts:
  - -2.852
  - 2.852
  post_radius: 0.08
- type: plate
  name: ob8
  x: 80.5
  y: 11.354
  width: 6.9
  thickness: 0.394
  yaw: 93.711
  bottom: 2.596
  top: 11.908
  posts:
  - -2.76
  - 2.76
  post_radius: 0.08
- type: plate
  name: ob9
  x: 103.879
  y: 75.96
  width: 3.652
  thickness: 0.322
  yaw: 142.739
  bottom: 32.8
  top: 52.675
- type: palm
  name: ob10
  x: -23.291
  y: 67.6
  top: 33.824
  trunk_radius: 0.267
  crown_radius: 2.231
  crown_base: 26.889
- type: plate
  name: ob11
  x: 4.815
  y: 3.918
  width: 4.462
  thickness: 0.381
  yaw: 177.198
  bottom: 9.842
  top: 14.179
  posts:
  - -1.785
  - 1.785
  post_radius: 0.08
- type: box
  name: ob12
  x: -37.607
  y: 101.176
  length: 7.216
  width: 16.205
  yaw: 135.416
  base: 0.0
  top: 12.517
