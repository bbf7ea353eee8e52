kind: implement
name: plough-3-furrow
description: "a three-furrow mounted mouldboard plough, 12 in (0.30 m) bottoms, on the three-point hitch"
source: "draft: ASABE D497 mouldboard plough (A 652, B 0, C 5.1; medium texture F_i 0.70); mass and geometry estimates for a plough of this size"

mass: 520 kg                      # estimate: 3 x 12 in mounted ploughs weigh 450-650 kg
cg_distance: 1.10 m               # estimate: behind the lower-link points
cg_height: 0.55 m                 # estimate: frame about 0.5 m up when working
# Estimates: a frame 2.2 m long and about 1 m wide.
roll_inertia: 60 kg*m^2
pitch_inertia: 210 kg*m^2
yaw_inertia: 255 kg*m^2

resistance_distance: 1.20 m       # estimate: the middle bottom's share behind the links
resistance_height: -0.09 m        # estimate: half the working depth below the surface
vertical_draft_ratio: 0.2         # estimate: the soil pulls a mouldboard down by about a fifth of its draft

draft:
  kind: asabe-d497
  texture_factor: 0.70            # D497 medium soils
  # D497 gives A in N per metre of width per cm of depth and C per (km/h)^2; here in SI.
  a: 65200 Pa                     # 652 N/(m cm)
  b: 0 N*s/m^3
  c: 6610 N*s^2/m^4               # 5.1 N/(m cm (km/h)^2) x 1296
  width: 0.90 m                   # 3 x 0.30 m
  depth: 0.18 m                   # working depth at lift 0
