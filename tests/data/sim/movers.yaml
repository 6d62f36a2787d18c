# A pole coming head-on along the sweep line of line.yaml, and one crossing it from the side.
obstacles:
  - {type: cylinder, x: 38, y: 2, radius: 0.4, base: 0, top: 8, velocity: [-1.5, 0]}
  - {type: cylinder, x: 28, y: -14, radius: 0.4, base: 0, top: 8, track: [[0, 28, -14], [30, 28, 16]]}
