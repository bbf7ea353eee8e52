kind: implement
name: mower-2.4m
description: "a 2.4 m rear-mounted disc mower, carried in line with the tractor (its side offset is left out)"
source: "estimates for a mower of this size; draft: an estimate of cutting and skid friction"

mass: 480 kg                      # estimate
cg_distance: 0.80 m               # estimate
cg_height: 0.45 m                 # estimate
roll_inertia: 230 kg*m^2          # estimate: 2.4 m across
pitch_inertia: 40 kg*m^2          # estimate
yaw_inertia: 250 kg*m^2           # estimate

resistance_distance: 0.90 m
resistance_height: 0.05 m         # the cutter bar, just above the ground
vertical_draft_ratio: 0.0

draft:
  kind: constant
  pull: 1.2 kN                    # estimate: cutting and skid friction
  depth: 0 m                      # it does not work the soil: its draft does not depend on the lift
