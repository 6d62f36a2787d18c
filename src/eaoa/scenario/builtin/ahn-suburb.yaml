# A 100 m x 80 m field over a Dutch suburb (Delft, AHN), the obstacles read from a real digital
# surface model: data/terrain/ahn-suburb-dsm.tif, cropped from the national AHN LiDAR survey's
# 0.5 m DSM (EPSG:7415, RD New + NAP heights; see data/terrain/README.md). Houses, garden trees
# and hedges stand 2–16 m above the ground; the ground (no DTM given) is the DSM's 40 m
# morphological opening, and every 0.5 m cell more than 2 m above it is an exact prism. At 12 m
# the UAV meets roofs and crowns that reach above its altitude: EAOA passes them through the
# frontal view rendered from the raster itself.
name: ahn-suburb
description: "Real surface model: a 100 x 80 m field over a Dutch suburb (AHN 0.5 m DSM), houses and trees as raster prisms."
# origin is home, the take-off point (SPEC §14): a free spot in the field (no roof or crown
# within 5 m of its column), 8 m east and 18 m south of the field's centre
area: {polygon: [[-58, -22], [42, -22], [42, 58], [-58, 58]]}
origin: {lat: 52.04557495490638, lon: 4.201383517375339, alt: 0.0}
uav: {altitude: 12, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 1.0, max_altitude: 40}
frame: {h_min: 0, h_max: 25, max_growth: 3}
obstacles:
  - {source: dsm, file: data/terrain/ahn-suburb-dsm.tif, min_height: 2}
