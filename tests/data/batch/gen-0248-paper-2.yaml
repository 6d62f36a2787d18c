name: gen-0248-paper-2
description: generated on paper-2, seed 220680473
area:
  polygon:
  - - -32.373
    - -70.532
  - - -139.143
    - 12.585
  - - -32.895
    - 171.037
  - - 17.627
    - 133.232
  - - 9.271
    - 114.532
  - - 104.242
    - 43.618
  - - 89.987
    - -29.171
  - - 105.805
    - -45.576
  - - 79.371
    - -164.369
  - - 11.883
    - -138.188
  - - -55.091
    - -100.136
uav:
  altitude: 11.404
  clearance: 0.409
  max_altitude: 25.347
grid:
  cell_width: 20.84
  cell_length: 17.885
  sweep_angle: 136.467
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: paper-2
    seed: 220680473
origin:
  lat: 43.715722682314244
  lon: 10.462221739224375
  alt: 7.158435
obstacles:
- type: plate
  name: ob0
  x: -61.603
  y: 115.694
  width: 5.437
  thickness: 0.241
  yaw: 27.771
  bottom: 5.398
  top: 10.322
  posts:
  - -2.175
  - 2.175
  post_radius: 0.08
- type: box
  name: ob1
  x: 90.852
  y: -30.068
  length: 10.534
  width: 10.913
  yaw: 137.506
  base: 0.0
  top: 15.058
- type: cylinder
  name: ob2
  x: -67.354
  y: 114.849
  radius: 1.37
  base: 0.0
  top: 11.915
- type: plate
  name: ob3
  x: 62.663
  y: 69.861
  width: 3.561
  thickness: 0.168
  yaw: 96.268
  bottom: 7.276
  top: 21.364
- type: plate
  name: ob4
  x: -64.641
  y: 120.658
  width: 2.673
  thickness: 0.247
  yaw: 27.692
  bottom: 0.84
  top: 10.974
  posts:
  - -1.069
  - 1.069
  post_radius: 0.08
- type: plate
  name: ob5
  x: -109.253
  y: 52.556
  width: 4.167
  thickness: 0.338
  yaw: 35.471
  bottom: 9.385
  top: 15.347
  posts:
  - -1.667
  - 1.667
  post_radius: 0.08
