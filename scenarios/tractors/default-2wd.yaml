kind: tractor
name: default-2wd
description: "2WD tractor of about 50 kW and 3 t, the seed's 7.50-18 front tyre; the project's default"
source: "facts.md section 5 (ranges of Ford 5000, MF 85, MTZ-80 and extension notes); estimates marked as such"

# Whole tractor, operating mass (facts.md: 2600-3500 kg; "about 3 t" with 5.2 kN per front tyre).
mass: 3000 kg
wheelbase: 2.30 m                   # facts.md: 2.22-2.43 m
# Chosen so that each front tyre carries the 5.2 kN of Table 4.1: 35.3 % of the weight on the front axle.
cg_ahead_of_rear_axle: 0.8128 m
cg_height: 0.98 m                   # about 0.25 m above the rear axle centre (facts.md)
# Inertia about the centre of mass. Estimates (not found published): radii of gyration 0.71 m in
# roll, 1.13 m in pitch and 1.08 m in yaw.
roll_inertia: 1500 kg*m^2
pitch_inertia: 3800 kg*m^2
yaw_inertia: 3500 kg*m^2

front:
  tyre: 7.50x18-table-4.1
  tyre_model: ""                    # "": the project's default model, spoke
  tyre_map: auto                    # tabulate the slow models once, interpolate each step
  track: 1.50 m                     # facts.md: 1.32-2.03 m, adjustable
  wheel_inertia: 3.0 kg*m^2         # estimate: about 45 kg of wheel and tyre, radius of gyration 0.26 m
  tyre_vertical_damping_ratio: 0.15 # estimate: tractor tyres are lightly damped
rear:
  tyre: 13.6-38-estimate
  tyre_model: ""
  tyre_map: auto
  track: 1.60 m                     # facts.md: 1.40-2.10 m, adjustable
  wheel_inertia: 40 kg*m^2          # estimate: about 150 kg of wheel and tyre, radius of gyration 0.52 m
  tyre_vertical_damping_ratio: 0.15 # estimate

front_axle:
  pivot_height: 0.60 m              # estimate: a little above the front wheel centres
  oscillation_stop: 11 deg          # estimate: typical 10-12 deg each way
  mass: 250 kg                      # estimate: beam, hubs, steering and both front wheels
  roll_inertia: 80 kg*m^2           # estimate: wheels at +-0.75 m plus the beam
  pitch_inertia: 15 kg*m^2          # estimate
  yaw_inertia: 80 kg*m^2            # estimate

driveline:
  engine:
    rated_speed: 2200 rpm           # estimate for a 50 kW tractor diesel
    rated_torque: 217 N*m           # 50 kW at 2200 rpm (facts.md: about 50 kW)
    torque_backup: 0.15             # estimate: 15 % more torque at the peak-torque speed
    peak_torque_speed: 1400 rpm     # estimate
    idle_speed: 800 rpm             # estimate
    governor_droop: 0.08            # estimate: high idle 8 % above rated speed
    friction_torque: 20 N*m         # estimate, at rated speed, proportional to speed
    inertia: 1.0 kg*m^2             # estimate: engine, flywheel and gearbox input
    clutch_slip_speed: 1000 rpm     # estimate: below it the clutch slips (start-up, stall)
  # Estimates: 2.0 to 30 km/h at rated speed with the 13.6-38 (facts.md: top road speed 30-40 km/h).
  forward_ratios: "16.0, 10.5, 7.3, 5.0, 3.3, 2.3, 1.5, 1.05"
  reverse_ratios: "12.0, 4.0"
  final_drive_ratio: 20             # estimate: bevel and final reduction
  efficiency: 0.90                  # estimate
  front_drive_available: false      # 2WD
  front_lead: 1.03                  # estimate, used only with front drive
  brakes:
    rear_brake_torque_max: 8 kN*m   # estimate, each rear wheel: locks the wheel at mu 0.8
    parking_brake_torque: 6 kN*m    # estimate, each rear wheel: holds the tractor on 25 deg
    lock_speed: 1e-5 rad/s          # regularisation: a held wheel creeps at most this fast

steering:
  max_angle: 40 deg                 # estimate, mean (bicycle) angle
  max_rate: 35 deg/s                # estimate, hydrostatic steering

hitch:
  x: -0.45 m                        # estimate: drawbar pin behind the rear axle
  height: 0.45 m                    # estimate: within the 0.33-0.56 m of the standards

low_speed:
  deflection_damping_ratio: 1.0     # estimate: bristle damper, critical for the static wheel load
  deflection_damping_fade_speed: 0.5 m/s  # estimate
  rolling_resistance_hold_speed: 0.05 m/s # regularisation of rolling resistance at rest
