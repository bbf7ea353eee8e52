kind: tyre
name: dup-key-tyre
unloaded_radius: 0.42 m
section_width: 0.19 m
section_height: 0.19 m
contact_width: 0.19 m
contact_length: 0.36 m
longitudinal_stiffness: 3.2 MN/m^3
lateral_stiffness: 1.4 MN/m^3
deflection: 0.04 m
rated_load: 5.2 kN
spoke:
  spacing: 1 deg
  spacing: 2 deg
