kind: tyre
name: stiff-front
base: 7.50x18-table-4.1
description: "The 7.50 x 18 with ten times its vertical stiffness and standstill tread spring (tests only): a near-rigid wheel for the tilt table's closed form"
deflection: 0.004 m
# and ten times its tread spring at standstill (docs/models.md section 11: C_alpha / sigma_y)
relaxation_length: 0.042 m
longitudinal_relaxation_length: 0.021 m
