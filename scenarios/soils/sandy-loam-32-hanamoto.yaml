kind: soil
name: sandy-loam-32-hanamoto
description: "Sandy loam, 32% moisture (Hanamoto)"
source: "J. Y. Wong, Theory of Ground Vehicles, table of terrain values (via ../shared/reference/facts.md)"
cohesion: 5.17 kPa
friction_angle: 11 deg
sinkage_exponent: 0.5
cohesive_modulus: 0.77 kN/m^1.5
frictional_modulus: 51.91 kN/m^2.5
shear_deformation_modulus: 2.5 cm
shear_deformation_modulus_reason: "Wong's table gives no Janosi K; sandy loam: 2.5 cm, beside the seed's 2.9 cm for a medium sandy loam"
