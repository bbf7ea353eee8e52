kind: implement
name: front-weight-600kg
description: "a 600 kg front weight block on the front linkage"
source: "estimates: a cast block of about 0.5 x 0.9 x 0.4 m"

mass: 600 kg
cg_distance: 0.35 m               # ahead of the front linkage's lower-link points
cg_height: 0.55 m
# A solid block 0.5 m long, 0.9 m wide and 0.4 m high: m (a^2 + b^2) / 12.
roll_inertia: 48.5 kg*m^2
pitch_inertia: 20.5 kg*m^2
yaw_inertia: 53 kg*m^2

draft:
  kind: none
