name: gen-6894-demo
description: generated on demo, seed 3045879587
area:
  polygon:
  - - 102.198
    - -39.804
  - - -33.227
    - 28.235
  - - 17.802
    - 129.804
  - - 153.227
    - 61.765
uav:
  altitude: 9.643
  clearance: 0.638
  max_altitude: 29.275
grid:
  cell_width: 21.825
  cell_length: 11.258
  sweep_angle: null
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: demo
    seed: 3045879587
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: box
  name: ob0
  x: 84.315
  y: -37.784
  length: 14.953
  width: 4.626
  yaw: 155.961
  base: 0.0
  top: 41.869
- type: plate
  name: ob1
  x: 84.542
  y: -37.876
  width: 4.669
  thickness: 0.397
  yaw: 47.169
  bottom: 7.8
  top: 9.667
- type: cylinder
  name: ob2
  x: 118.803
  y: 5.786
  radius: 0.357
  base: 0.0
  top: 5.863
- type: tree
  name: ob3
  x: 115.413
  y: -0.961
  top: 23.983
  trunk_radius: 0.375
  crown_radius: 4.952
  crown_base: 8.715
- type: cylinder
  name: ob4
  x: 138.399
  y: 44.79
  radius: 1.554
  base: 0.0
  top: 1.67
- type: cylinder
  name: ob5
  x: 140.159
  y: 48.064
  radius: 0.438
  base: 0.0
  top: 6.005
- type: cylinder
  name: ob6
  x: 93.132
  y: -31.88
  radius: 1.733
  base: 0.0
  top: 21.775
