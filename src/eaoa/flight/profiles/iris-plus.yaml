name: iris-plus
description: 3DR Iris+ quadrotor, ArduCopter (EG-CPP flights near Pisa, Oct 2017)
waypoint_mode: pass
speed_change: next-leg
corner_law: wpnav3
parameters:
  mass:
    value: 1.282
    unit: kg
    source: '3DR Iris+ datasheet: 1282 g with 5100 mAh battery'
  rotor_area:
    value: 0.183
    unit: m^2
    source: 4 rotors of 9.5 in (R = 0.1207 m), Iris+ datasheet
  air_density:
    value: 1.225
    unit: kg/m^3
    source: ISA sea level (Pisa field, 10 m)
  cruise_speed:
    value: 5.0
    unit: m/s
    source: ArduCopter WPNAV_SPEED default 500 cm/s
  max_speed:
    value: 18.0
    unit: m/s
    source: '3DR Iris+ spec sheet: top speed about 40 mph (18 m/s); WPNAV_SPEED accepts up to 20 m/s'
  accel:
    value: 2.0
    unit: m/s^2
    source: 'ArduCopter 3.x: the waypoint target accelerates at 2·WPNAV_ACCEL (default 100 cm/s²); NTUN DAcc 99th percentile
      1.94 and 2.00 m/s² in both flights'
    range:
    - 1.0
    - 4.0
  jerk:
    value: 5.0
    unit: m/s^3
    source: 'assumed: ArduCopter 3.x has no jerk limit (the attitude response sets it); not identified by pass-through flights'
    range:
    - 1.0
    - 20.0
  accel_z:
    value: 1.0
    unit: m/s^2
    source: ArduCopter WPNAV_ACCEL_Z default 100 cm/s^2
  climb_speed:
    value: 2.5
    unit: m/s
    source: ArduCopter WPNAV_SPEED_UP default 250 cm/s
  descent_speed:
    value: 1.5
    unit: m/s
    source: ArduCopter WPNAV_SPEED_DN default 150 cm/s
  land_speed:
    value: 0.5
    unit: m/s
    source: ArduCopter LAND_SPEED default 50 cm/s
  land_slow_alt:
    value: 10.0
    unit: m
    source: ArduCopter LAND_ALT_LOW default 1000 cm
  takeoff_delay:
    value: 0.0
    unit: s
    source: '0: the mission window starts after the take-off'
  rtl_alt:
    value: 15.0
    unit: m
    source: ArduCopter RTL_ALT default 1500 cm
  rtl_loiter:
    value: 5.0
    unit: s
    source: ArduCopter RTL_LOIT_TIME default 5000 ms
  corner_radius:
    value: 2.0
    unit: m
    source: ArduCopter WPNAV_RADIUS default 200 cm
  corner_keep:
    value: 0.0843319
    unit: '1'
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (speed series and times, least squares)'
    range:
    - 0.0
    - 1.0
    identified: true
    interval:
    - 0.0709432
    - 0.0977206
  stop_settle:
    value: 0.0
    unit: s
    source: 'assumed: ArduCopter goes on as soon as the waypoint is reached'
  yaw_rate:
    value: 60.0
    unit: deg/s
    source: assumed (ArduCopter-class yaw rate); used only at stops, none in these missions
  induced_factor:
    value: 2.01379
    unit: '1'
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (logged power and energies, bounded least squares
      with priors)'
    range:
    - 1.5
    - 4.0
    prior: 1.8
    identified: false
    interval:
    - 1.5
    - 2.78759
  wake_share:
    value: 0.0
    unit: '1'
    source: 'default: forward flight relieves all induced power (Glauert''s inflow)'
  profile_power:
    value: 102.684
    unit: W
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (logged power and energies, bounded least squares
      with priors)'
    range:
    - 0.0
    - 120.0
    prior: 100.0
    identified: false
    interval:
    - 58.2357
    - 120.0
  tip_speed:
    value: 120.0
    unit: m/s
    source: 9.5 in props at ~9500 rpm hover
  drag_area:
    value: 0.00672753
    unit: m^2
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (logged power and energies, bounded least squares
      with priors)'
    range:
    - 0.005
    - 0.1
    prior: 0.03
    identified: false
    interval:
    - 0.005
    - 0.0524899
  accel_factor:
    value: 0.725319
    unit: '1'
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (logged power and energies, bounded least squares
      with priors)'
    range:
    - 0.3
    - 3.0
    prior: 1.0
    identified: false
    interval:
    - 0.3
    - 2.04306
  climb_efficiency:
    value: 0.704325
    unit: '1'
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (logged power and energies, bounded least squares
      with priors)'
    range:
    - 0.2
    - 0.9
    prior: 0.7
    identified: false
    interval:
    - 0.300785
    - 0.9
  descent_factor:
    value: 0.1999
    unit: '1'
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (logged power and energies, bounded least squares
      with priors)'
    range:
    - 0.0
    - 0.5
    identified: false
    interval:
    - 0.0
    - 0.444894
  avionics_power:
    value: 6.0
    unit: W
    source: 'assumed: Pixhawk, GPS and telemetry radio'
  battery_capacity:
    value: 56.6
    unit: Wh
    source: 3S 5100 mAh LiPo, 11.1 V (Iris+ datasheet)
  usable_fraction:
    value: 0.8
    unit: '1'
    source: 'common LiPo practice: land at 20 % left'
  reserve_fraction:
    value: 0.0
    unit: '1'
    source: no reserve beyond usable_fraction
