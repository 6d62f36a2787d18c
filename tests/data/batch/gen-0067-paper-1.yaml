name: gen-0067-paper-1
description: generated on paper-1, seed 2989004251
area:
  polygon:
  - - -23.074
    - -12.041
  - - -26.164
    - 4.451
  - - -14.785
    - 6.583
  - - -17.875
    - 23.074
  - - 16.262
    - 29.471
  - - 10.081
    - 62.454
  - - 21.46
    - 64.586
  - - 18.37
    - 81.078
  - - 29.749
    - 83.21
  - - 26.658
    - 99.701
  - - 72.174
    - 108.231
  - - 90.716
    - 9.283
uav:
  altitude: 10.902
  clearance: 0.403
  max_altitude: 18.027
grid:
  cell_width: 13.537
  cell_length: 8.194
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-1
    seed: 2989004251
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: box
  name: ob0
  x: 7.895
  y: 0.649
  length: 14.854
  width: 3.197
  yaw: 10.614
  base: 0.0
  top: 6.945
- type: box
  name: ob1
  x: 91.213
  y: 23.149
  length: 11.498
  width: 9.81
  yaw: 38.706
  base: 0.0
  top: 11.483
