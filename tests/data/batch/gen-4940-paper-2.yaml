name: gen-4940-paper-2
description: generated on paper-2, seed 1543175604
area:
  polygon:
  - - -35.204
    - 55.031
  - - 72.254
    - 92.793
  - - 136.08
    - -54.571
  - - 86.312
    - -73.134
  - - 76.876
    - -58.704
  - - -16.571
    - -93.667
  - - -61.621
    - -50.437
  - - -80.437
    - -54.169
  - - -152.517
    - 18.627
  - - -103.256
    - 54.495
  - - -45.823
    - 84.594
uav:
  altitude: 10.827
  clearance: 0.431
  max_altitude: 24.865
grid:
  cell_width: 21.716
  cell_length: 19.032
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-2
    seed: 1543175604
origin:
  lat: 43.715722682314244
  lon: 10.462221739224375
  alt: 7.158435
obstacles:
- type: cylinder
  name: ob0
  x: 105.388
  y: 21.745
  radius: 0.871
  base: 0.0
  top: 33.927
- type: cylinder
  name: ob1
  x: 103.702
  y: 16.254
  radius: 1.894
  base: 0.0
  top: 5.725
- type: palm
  name: ob2
  x: -65.889
  y: 81.992
  top: 21.356
  trunk_radius: 0.246
  crown_radius: 1.675
  crown_base: 14.312
- type: box
  name: ob3
  x: 98.477
  y: 26.084
  length: 6.685
  width: 13.469
  yaw: 126.418
  base: 0.0
  top: 20.578
- type: palm
  name: ob4
  x: -36.39
  y: 56.328
  top: 10.064
  trunk_radius: 0.168
  crown_radius: 3.522
  crown_base: 4.247
- type: tree
  name: ob5
  x: 91.198
  y: 54.507
  top: 10.337
  trunk_radius: 0.388
  crown_radius: 2.018
  crown_base: 8.223
- type: palm
  name: ob6
  x: -27.639
  y: -78.15
  top: 20.097
  trunk_radius: 0.461
  crown_radius: 3.516
  crown_base: 14.83
- type: box
  name: ob7
  x: 129.438
  y: -33.782
  length: 6.369
  width: 13.127
  yaw: 12.834
  base: 0.0
  top: 11.457
- type: palm
  name: ob8
  x: 129.091
  y: -38.434
  top: 5.544
  trunk_radius: 0.434
  crown_radius: 2.826
  crown_base: 2.75
- type: palm
  name: ob9
  x: 77.653
  y: 85.781
  top: 23.27
  trunk_radius: 0.154
  crown_radius: 3.797
  crown_base: 9.816
- type: box
  name: ob10
  x: 47.04
  y: 60.689
  length: 56.928
  width: 5.447
  yaw: 23.418
  base: 0.0
  top: 39.156
- type: cylinder
  name: ob11
  x: -31.681
  y: -42.759
  radius: 1.09
  base: 0.0
  top: 17.155
