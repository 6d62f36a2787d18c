name: m100
description: DJI Matrice 100 package-delivery quadcopter (CMU flights, Pittsburgh 2019)
waypoint_mode: stop
speed_change: immediate
corner_law: arc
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
    value: 2.09051
    unit: m/s^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 2.07541
    - 2.10561
  jerk:
    value: 15.22
    unit: m/s^3
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 10.3682
    - 20.0718
  accel_z:
    value: 3.87787
    unit: m/s^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 3.82715
    - 3.92858
  climb_speed:
    value: 3.15072
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 3.1439
    - 3.15755
  descent_speed:
    value: 2.62362
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 2.61582
    - 2.63142
  land_speed:
    value: 0.948664
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 0.945286
    - 0.952041
  land_slow_alt:
    value: 20.0
    unit: m
    source: 'CMU logs: the descent slows from about 3 m/s to about 1 m/s some 20 m above ground'
  takeoff_delay:
    value: 4.63008
    unit: s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 4.58406
    - 4.67611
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
  corner_keep:
    value: 1.0
    unit: '1'
    source: 'unused: the M100 stops at waypoints'
  stop_settle:
    value: 0.0696587
    unit: s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 0.042463
    - 0.0968544
  yaw_rate:
    value: 90.0
    unit: deg/s
    source: assumed DJI yaw rate; one route only, so its share of the stop time is not identifiable
  induced_factor:
    value: 1.95284
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 1.2
    - 4.0
    prior: 1.8
    identified: true
    interval:
    - 1.77369
    - 2.13199
  wake_share:
    value: 0.5
    unit: '1'
    source: 'prior: half the induced power not relieved by forward flight'
    range:
    - 0.0
    - 0.9
    prior: 0.5
  profile_power:
    value: 2.8806
    unit: W
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.0
    - 250.0
    prior: 0.0
    identified: true
    interval:
    - 0.0
    - 45.7173
  tip_speed:
    value: 140.0
    unit: m/s
    source: 13 in props
  drag_area:
    value: 0.199775
    unit: m^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.02
    - 0.5
    prior: 0.2
    identified: true
    interval:
    - 0.148543
    - 0.251008
  accel_factor:
    value: 1.21563
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.3
    - 3.0
    prior: 1.0
    identified: false
    interval:
    - 0.360947
    - 2.07032
  climb_efficiency:
    value: 0.95
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.3
    - 0.95
    prior: 0.7
    identified: true
    interval:
    - 0.741111
    - 0.95
  descent_factor:
    value: 0.2
    unit: '1'
    source: 'assumed: a fifth of m·g·|vz| saved in descent'
    range:
    - 0.0
    - 0.5
    prior: 0.2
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
