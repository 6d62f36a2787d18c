name: m100
description: DJI Matrice 100 package-delivery quadcopter (CMU flights, Pittsburgh 2019)
waypoint_mode: stop
parameters:
  mass:
    value: 3.68
    unit: kg
    source: DJI M100 + TB48D + CMU delivery rig; payload-0 vs 0.5 kg hover power ratio in the CMU logs (P ~ m^1.5) agrees
  rotor_area:
    value: 0.37
    unit: m^2
    source: 4 DJI 1345 props (R = 0.1715 m), M100 datasheet
  air_density:
    value: 1.2
    unit: kg/m^3
    source: ISA at Pittsburgh, ~300 m
  cruise_speed:
    value: 5.0
    unit: m/s
    source: assumed default mission speed; the CMU missions set their own
  max_speed:
    value: 17.0
    unit: m/s
    source: 'DJI M100 datasheet: max speed 17 m/s (ATTI)'
  accel:
    value: 2.09891
    unit: m/s^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  jerk:
    value: 20.0
    unit: m/s^3
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  accel_z:
    value: 3.98049
    unit: m/s^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  climb_speed:
    value: 3.04857
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  descent_speed:
    value: 2.55649
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  land_speed:
    value: 0.948967
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  land_slow_alt:
    value: 20.0
    unit: m
    source: 'CMU logs: the descent slows from about 3 m/s to about 1 m/s some 20 m above ground'
  takeoff_delay:
    value: 4.25962
    unit: s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  rtl_alt:
    value: 20.0
    unit: m
    source: DJI Go default RTH altitude
  rtl_loiter:
    value: 0.0
    unit: s
    source: DJI RTH has no loiter
  corner_radius:
    value: 1.0
    unit: m
    source: 'unused: the M100 stops at waypoints'
  stop_settle:
    value: 0.0
    unit: s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (times, least squares)'
  yaw_rate:
    value: 90.0
    unit: deg/s
    source: assumed DJI yaw rate; one route only, so its share of the stop time is not identifiable
  induced_factor:
    value: 1.9808
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (energies, linear least squares)'
  profile_power:
    value: 0.0
    unit: W
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (energies, linear least squares)'
  tip_speed:
    value: 140.0
    unit: m/s
    source: 13 in props
  drag_area:
    value: 0.216877
    unit: m^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (energies, linear least squares)'
  accel_factor:
    value: 0.0
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (energies, linear least squares)'
  climb_efficiency:
    value: 1.0
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (energies, linear least squares)'
  descent_factor:
    value: 0.2
    unit: '1'
    source: 'assumed: a fifth of m·g·|vz| saved in descent'
  avionics_power:
    value: 30.0
    unit: W
    source: 'assumed: flight controller, radios and the CMU rig''s computer and sensors; the fit would trade it for induced
      power'
  battery_capacity:
    value: 129.96
    unit: Wh
    source: DJI TB48D 5700 mAh 22.8 V
  usable_fraction:
    value: 0.85
    unit: '1'
    source: common practice
  reserve_fraction:
    value: 0.0
    unit: '1'
    source: no reserve beyond usable_fraction
