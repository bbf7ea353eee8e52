kind: soil
name: sandy-loam-23-michigan
description: "Sandy loam, 23% moisture (Michigan)"
source: "J. Y. Wong, Theory of Ground Vehicles, table of terrain values (via ../shared/reference/facts.md)"
cohesion: 9.65 kPa
friction_angle: 35 deg
sinkage_exponent: 0.4
cohesive_modulus: 11.42 kN/m^1.4
frictional_modulus: 808.96 kN/m^2.4
shear_deformation_modulus: 2.5 cm
shear_deformation_modulus_reason: "Wong's table gives no Janosi K; sandy loam: 2.5 cm, beside the seed's 2.9 cm for a medium sandy loam"
