kind: tyre
name: 7.50x18-table-4.1
description: "7.50 x 18 tractor front tyre of the seed: Table 4.1 contact and stiffness, chapter 5 spoke set"
source: "seed, Table 4.1 and section 5.3; radius and section from the 7.50-18 size code (estimates)"

# Geometry. The 7.50-18 size code: 18 in rim (0.457 m), 7.5 in (0.19 m) section, aspect ratio
# about 1 for a bias-ply tractor front tyre, so an overall diameter of about 0.84 m.
unloaded_radius: 0.42 m
section_width: 0.19 m
section_height: 0.19 m
deflection: 0.04 m            # loaded deflection on hard ground at the rated load: l^2/(8R) for l = 0.36 m
rated_load: 5.2 kN            # Table 4.1's W, the load of that deflection

# Contact patch and tread stiffness (Table 4.1).
contact_width: 0.204 m
contact_length: 0.36 m
longitudinal_stiffness: 2950 kN/m^3   # C'x, per unit slip
lateral_stiffness: 1115 kN/m^3        # C'y, per rad
tread_stiffness: 1115 kN/m^3          # C' of Schwanghart (eq. 2.19): taken equal to C'y

# Transient lag (eq. 2.13): lateral relaxation length about the rolling radius (section 2.1.2).
relaxation_length: 0.42 m
longitudinal_relaxation_length: 0.21 m

# Empirical model (eq. 2.2, 2.11): estimates for this tyre on the Table 4.1 sandy loam, chosen so
# that the initial slopes B.LFC'max = 2.83 /rad and B_s.COTmax = 7.5 equal C'y b l^2 / (2W) and
# C'x b l^2 / (2W) of the strip models at W = 5.2 kN (docs/models.md).
empirical:
  lateral_force_coefficient_max: 0.55
  lateral_shape_factor: 5.14 1/rad
  traction_coefficient_max: 0.60
  traction_shape_factor: 12.5
  krick_coefficient: 5e-5 1/N

# Spoke stiffness parameters of chapter 5 (section 5.3). K1, K4 and K5 are per radian of tread arc
# (a 1 deg spoke has 1/57.3 of them). The seed's 4.8 kN, 64 1/m, 14 kN/m and 15.4 kN/m fit no reading
# of this tyre on hard ground, so the set is calibrated there as section 5.3 did, against this file's
# own data (docs/models.md 10.6): K2 so that a spoke works at the point of its radial law where the
# seed's set works (K2 DR = 0.14 at the rated load, the 0.04 m deflection); K1 so that the tyre
# deflects 0.04 m at 5.2 kN on a rigid surface (contact length 0.359 m against Table 4.1's 0.36 m);
# K4 = C'x b R, the tread's circumferential stiffness per radian; K5 so that the cornering stiffness
# on hard ground is C'y b l^2 / 2 (14.7 kN/rad) with the softening of K6, K7, which are the seed's.
spoke:
  radial_force_max: 62.6 kN/rad          # K1 (seed: 4.8 kN)
  radial_shape: 3.52 1/m                 # K2 (seed: 64 1/m)
  circumferential_stiffness: 252.8 kN/m/rad  # K4 = 2950 kN/m^3 x 0.204 m x 0.42 m (seed: 14 kN/m)
  lateral_stiffness: 106 kN/m/rad        # K5 (seed: 15.4 kN/m)
  lateral_softening: 100                 # K6, with DR in metres (seed)
  lateral_softening_exponent: 1.95       # K7 (seed)
  spacing: 1.5 deg                       # numerical (K1, K4, K5 are per radian): forces within 0.3 % of 0.25 deg

# Choices where the seed offers alternatives (the defaults, written out).
models:
  grecenko:
    shear_law: exponential        # or bilinear (eq. 2.25)
  schwanghart:
    pressure: parabolic           # or constant (Fig. 2.11)
    shear_law: exponential
    sidewall: true                # passive sidewall force, eq. 2.54
    strip_count: 100
  extended:
    strip_count: 100
  empirical:
    combination: friction-ellipse # or krick-linear (eq. 2.10)
    mobility_fit: none            # or gee-clough, mcallister-cross-ply, mcallister-radial-ply (needs soil cone_index)
