kind: soil
name: rubicon-sandy-loam-43
description: "Rubicon sandy loam, 43% moisture"
source: "J. Y. Wong, Theory of Ground Vehicles, table of terrain values (via ../shared/reference/facts.md)"
cohesion: 3.7 kPa
friction_angle: 29.8 deg
sinkage_exponent: 0.66
cohesive_modulus: 6.9 kN/m^1.66
frictional_modulus: 752 kN/m^2.66
shear_deformation_modulus: 2.5 cm
shear_deformation_modulus_reason: "Wong's table gives no Janosi K; sandy loam: 2.5 cm, beside the seed's 2.9 cm for a medium sandy loam"
