kind: tyre
name: 13.6-38-estimate
description: "13.6-38 tractor rear tyre: every value an estimate, scaled from the seed's 7.50 x 18 (Table 4.1)"
source: "size code for radius and section (facts.md section 5); contact patch, stiffness, relaxation and spoke set scaled from Table 4.1 and section 5.3 (estimates)"

# Geometry from the 13.6-38 size code: 38 in rim (0.965 m), about 1.55 m overall diameter,
# 0.345 m section width (facts.md section 5); section height (1.55 - 0.965)/2 = 0.29 m.
unloaded_radius: 0.775 m
section_width: 0.345 m
section_height: 0.29 m
deflection: 0.04 m            # estimate: the loaded deflection of the 7.50 x 18, on hard ground
rated_load: 9.5 kN            # the static rear wheel load of the default tractor, the load of that deflection

# Contact patch (estimates): no published patch for this tyre was found, so b = 0.30 m (the lugs
# carry across most of the section) and l = 2 sqrt(2 R delta) = 0.50 m for the 0.04 m deflection of a 0.775 m radius.
contact_width: 0.30 m
contact_length: 0.50 m
# Tread stiffness per unit area taken equal to Table 4.1's (estimate: same construction class).
longitudinal_stiffness: 2950 kN/m^3   # C'x, per unit slip
lateral_stiffness: 1115 kN/m^3        # C'y, per rad
tread_stiffness: 1115 kN/m^3          # C' of Schwanghart (eq. 2.19): taken equal to C'y

# Transient lag (eq. 2.13): lateral relaxation length about the rolling radius (section 2.1.2);
# longitudinal half of it, as for the front tyre (estimate).
relaxation_length: 0.775 m
longitudinal_relaxation_length: 0.39 m

# Empirical model (eq. 2.2, 2.11), estimates: the same peaks as the 7.50 x 18 on the Table 4.1
# soil; shape factors chosen so that the initial slopes equal C'y b l^2/(2W) = 4.40 /rad and
# C'x b l^2/(2W) = 11.6 of the strip models at W = 9.5 kN, the static rear wheel load.
empirical:
  lateral_force_coefficient_max: 0.55
  lateral_shape_factor: 8.0 1/rad
  traction_coefficient_max: 0.60
  traction_shape_factor: 19.4
  krick_coefficient: 2.7e-5 1/N       # estimate: the front tyre's 5e-5 scaled by 5.2/9.5 kN

# Spoke set, per radian of tread arc, calibrated on hard ground by the rule of the 7.50 x 18
# (docs/models.md 10.6): K2 for K2 DR = 0.14 at the 0.04 m deflection; K1 for that deflection at
# 9.5 kN (contact length 0.494 m against this file's 0.50 m); K4 = C'x b R; K5 for a hard-ground
# cornering stiffness of C'y b l^2 / 2 = 41.8 kN/rad; K6 and K7 the seed's.
spoke:
  radial_force_max: 160 kN/rad           # K1
  radial_shape: 3.52 1/m                 # K2
  circumferential_stiffness: 686 kN/m/rad  # K4 = 2950 kN/m^3 x 0.30 m x 0.775 m
  lateral_stiffness: 301 kN/m/rad        # K5
  lateral_softening: 100                 # K6, with DR in metres
  lateral_softening_exponent: 1.95       # K7
  spacing: 1.5 deg                       # numerical (K1, K4, K5 are per radian): forces within 0.3 % of 0.25 deg
