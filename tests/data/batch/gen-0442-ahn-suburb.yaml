name: gen-0442-ahn-suburb
description: generated on ahn-suburb, seed 1135725790
area:
  polygon:
  - - -7.449
    - 96.291
  - - 68.261
    - 0.276
  - - -8.551
    - -60.291
  - - -84.261
    - 35.724
uav:
  altitude: 8.873
  clearance: 0.393
  max_altitude: 15.921
grid:
  cell_width: 21.128
  cell_length: 9.569
  sweep_angle: 11.809
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: ahn-suburb
    seed: 1135725790
no_fly_zones:
- polygon:
  - - -37.567
    - 20.086
  - - -34.514
    - 34.45
  - - -55.313
    - 38.871
  - - -58.366
    - 24.506
origin:
  lat: 52.04557495490638
  lon: 4.201383517375339
  alt: 0.0
obstacles:
- type: box
  name: ob0
  x: 14.529
  y: 43.135
  length: 6.046
  width: 14.427
  yaw: 113.037
  base: 0.0
  top: 10.579
- type: palm
  name: ob1
  x: -15.035
  y: 49.616
  top: 10.565
  trunk_radius: 0.285
  crown_radius: 1.354
  crown_base: 6.826
- type: tree
  name: ob2
  x: 63.128
  y: 8.756
  top: 10.568
  trunk_radius: 0.268
  crown_radius: 2.661
  crown_base: 2.514
- type: tree
  name: ob3
  x: -71.869
  y: 45.496
  top: 26.596
  trunk_radius: 0.141
  crown_radius: 4.489
  crown_base: 20.542
- type: box
  name: ob4
  x: -16.334
  y: 57.606
  length: 19.719
  width: 2.562
  yaw: 65.519
  base: 0.0
  top: 8.054
- type: palm
  name: ob5
  x: -71.08
  y: 45.364
  top: 12.353
  trunk_radius: 0.49
  crown_radius: 1.799
  crown_base: 6.981
- type: box
  name: ob6
  x: -53.214
  y: 27.503
  length: 37.258
  width: 5.557
  yaw: 11.809
  base: 0.0
  top: 13.74
- type: cylinder
  name: ob7
  x: -59.885
  y: 43.335
  radius: 1.255
  base: 0.0
  top: 10.027
