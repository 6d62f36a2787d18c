# The paper's Scenario 2 on ref. [31]'s own grid: the cells of the real EG-CPP missions flown over
# this field (2017-10-18, `2017-10-18_normal29.mission.txt` of [31]'s experiments: its NAV_WAYPOINTs
# are cell centres) instead of the 21.525 m square cells that `paper-2` reads from the text.
#
# Grid. The missions' waypoints stand on a regular east-west grid: 10 columns 20.831 m apart
# (lon steps of about 0.000259 deg) and 8 rows 21.1 m apart (lat steps of 0.00019 deg), fitted by
# least squares on the rounded coordinates; one centre is at 43.71514035 N, 10.46112187 E
# (`anchor`). [31] keeps the cells whose centre lies in the field; `min_coverage: 0.5` keeps the
# same 49 cells here (the 48 the mission flies through and the obstacle cell it leaves out).
# Everything else (field, trees, UAV, camera, energy) is `paper-2`'s.
name: paper-2-grid31
description: "The paper's Scenario 2 on ref. [31]'s own grid (the cell centres of its real EG-CPP missions)."
area: {file: data/real_flight_area.waypoints}
uav: {altitude: 10, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 0.5, max_altitude: 30}
camera: {footprint_fov: 100, aspect: 1.0, front_fov: 62}
grid: {cell_width: 21.1, cell_length: 20.831, sweep_angle: 0, min_coverage: 0.5,
       anchor: {lat: 43.71514035, lon: 10.46112187}}
frame: {h_min: 0, h_max: 15, max_growth: 3}
energy: {model: linear, lambda: 0.1164, gamma: 0.0173}
obstacles: {file: data/paper2_trees.geojson}
