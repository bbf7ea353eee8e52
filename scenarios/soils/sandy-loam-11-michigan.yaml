kind: soil
name: sandy-loam-11-michigan
description: "Sandy loam, 11% moisture (Michigan)"
source: "J. Y. Wong, Theory of Ground Vehicles, table of terrain values (via ../shared/reference/facts.md)"
cohesion: 4.83 kPa
friction_angle: 20 deg
sinkage_exponent: 0.9
cohesive_modulus: 52.53 kN/m^1.9
frictional_modulus: 1127.97 kN/m^2.9
shear_deformation_modulus: 2.5 cm
shear_deformation_modulus_reason: "Wong's table gives no Janosi K; sandy loam: 2.5 cm, beside the seed's 2.9 cm for a medium sandy loam"
