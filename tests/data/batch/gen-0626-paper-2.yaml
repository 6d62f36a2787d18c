name: gen-0626-paper-2
description: generated on paper-2, seed 369437930
area:
  polygon:
  - - 54.776
    - -36.469
  - - -28.998
    - -114.863
  - - -147.608
    - -4.861
  - - -109.244
    - 32.437
  - - -94.692
    - 22.958
  - - -22.702
    - 93.089
  - - 36.368
    - 71.495
  - - 52.205
    - 82.567
  - - 148.189
    - 44.669
  - - 117.31
    - -8.379
  - - 76.556
    - -59.422
uav:
  altitude: 14.014
  clearance: 0.811
  max_altitude: 31.911
grid:
  cell_width: 16.402
  cell_length: 10.442
  sweep_angle: 124.718
frame:
  h_min: 0.0
  h_max: 17.014
extra:
  generator:
    field: paper-2
    seed: 369437930
origin:
  lat: 43.715722682314244
  lon: 10.462221739224375
  alt: 7.158435
obstacles:
- type: box
  name: ob0
  x: 23.899
  y: -51.445
  length: 19.905
  width: 12.808
  yaw: 163.915
  base: 0.0
  top: 34.237
