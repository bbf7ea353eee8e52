kind: soil
name: heavy-clay-25-wes
description: "Heavy clay, 25% moisture (Waterways Experiment Station)"
source: "J. Y. Wong, Theory of Ground Vehicles, table of terrain values (via ../shared/reference/facts.md)"
cohesion: 68.95 kPa
friction_angle: 34 deg
sinkage_exponent: 0.13
cohesive_modulus: 12.7 kN/m^1.13
frictional_modulus: 1555.95 kN/m^2.13
shear_deformation_modulus: 0.6 cm
shear_deformation_modulus_reason: "Wong's table gives no Janosi K; clay: the published 0.6 cm"
