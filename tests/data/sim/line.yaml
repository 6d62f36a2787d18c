# One sweep line 40 m x 4 m flown at 5 m: the scene of the online tests and of docs/sim.md.
name: line
area:
  polygon: [[0, 0], [40, 0], [40, 4], [0, 4]]
uav: {altitude: 5.0, speed: 4.0, clearance: 0.5, max_altitude: 20.0}
grid: {cell_width: 4, cell_length: 4}
frame: {h_min: 1.0, h_max: 12.0}
