kind: soil
name: asphalt-wet
description: "Wet asphalt, a hard surface described by its friction coefficient"
source: "accident-reconstruction tables of tyre-road friction (typical peak 0.45-0.55; mid value), via ../shared/reference/facts.md"
surface: hard
friction_coefficient: 0.5
shear_deformation_modulus: 1 mm
shear_deformation_modulus_reason: "on a hard surface K is the sliding distance over which rubber friction builds up; 1 mm regularises Coulomb friction, small against tread deflections of centimetres"
