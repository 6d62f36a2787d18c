# A building the map does not have, right on the sweep line of line.yaml.
obstacles:
  - {type: box, x: 20, y: 2, length: 2, width: 3, yaw: 0, base: 0, top: 8}
