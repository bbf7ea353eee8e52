kind: soil
name: sandy-loam-22-lll
description: "Sandy loam, 22% moisture (Land Locomotion Lab)"
source: "J. Y. Wong, Theory of Ground Vehicles, table of terrain values (via ../shared/reference/facts.md)"
cohesion: 1.38 kPa
friction_angle: 38 deg
sinkage_exponent: 0.2
cohesive_modulus: 2.56 kN/m^1.2
frictional_modulus: 43.12 kN/m^2.2
shear_deformation_modulus: 2.5 cm
shear_deformation_modulus_reason: "Wong's table gives no Janosi K; sandy loam: 2.5 cm, beside the seed's 2.9 cm for a medium sandy loam"
