kind: soil
name: lean-clay-22-wes
description: "Lean clay, 22% moisture (Waterways Experiment Station)"
source: "J. Y. Wong, Theory of Ground Vehicles, table of terrain values (via ../shared/reference/facts.md)"
cohesion: 68.95 kPa
friction_angle: 20 deg
sinkage_exponent: 0.2
cohesive_modulus: 16.43 kN/m^1.2
frictional_modulus: 1724.69 kN/m^2.2
shear_deformation_modulus: 0.6 cm
shear_deformation_modulus_reason: "Wong's table gives no Janosi K; clay: the published 0.6 cm"
