# A 120 m x 100 m field by Autzen Stadium (Eugene, Oregon), the obstacles read from a LiDAR point
# cloud: data/terrain/autzen-stadium.laz, cropped from laspy's Autzen sample (NAD83 HARN Lambert,
# international feet, converted to metres on reading; see data/terrain/README.md). The cloud has
# classes 1 (unclassified: buildings, trees) and 2 (ground): the surface is the highest class-1
# return per 2 m cell (the cloud holds about 2 returns per m²: finer cells leave holes in the roofs), the ground the lowest class-2 return per cell.
name: autzen-stadium
description: "LiDAR obstacles: a 120 x 100 m field by Autzen Stadium, Oregon (LAZ point cloud gridded at 2 m)."
# origin is home, the take-off point (SPEC §14): a free spot in the field (nothing within 5 m
# of its column), 4 m west and 4 m south of the field's centre
area: {polygon: [[-56, -46], [64, -46], [64, 54], [-56, 54]]}
origin: {lat: 44.05067434277495, lon: -123.07124108228999, alt: 120.0}
uav: {altitude: 12, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 1.0, max_altitude: 50}
frame: {h_min: 0, h_max: 30, max_growth: 3}
obstacles:
  - {source: lidar, file: data/terrain/autzen-stadium.laz, classes: [1], resolution: 2.0}
