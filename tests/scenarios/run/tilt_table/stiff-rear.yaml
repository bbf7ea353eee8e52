kind: tyre
name: stiff-rear
base: 13.6-38-estimate
description: "The 13.6-38 with ten times its vertical stiffness and standstill tread spring (tests only): a near-rigid wheel for the tilt table's closed form"
deflection: 0.004 m
# and ten times its tread spring at standstill (docs/models.md section 11: C_alpha / sigma_y)
relaxation_length: 0.0775 m
longitudinal_relaxation_length: 0.039 m
