kind: tyre
name: 7.50x18-table-4.1
description: "7.50 x 18 tractor front tyre of the seed: Table 4.1 contact and stiffness, chapter 5 spoke set"
source: "seed, Table 4.1 and section 5.3; radius and section from the 7.50-18 size code (estimates)"

# Geometry. The 7.50-18 size code: 18 in rim (0.457 m), 7.5 in (0.19 m) section, aspect ratio
# about 1 for a bias-ply tractor front tyre, so an overall diameter of about 0.84 m.
unloaded_radius: 0.42 m
section_width: 0.19 m
section_height: 0.19 m
deflection: 0.04 m            # loaded deflection for the mobility number (eq. 2.3): l^2/(8R) for l = 0.36 m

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

# Spoke stiffness parameters of chapter 5 (section 5.3), fitted by the seed to hard-ground data.
spoke:
  radial_force_max: 4.8 kN            # K1
  radial_shape: 64 1/m                # K2
  circumferential_stiffness: 14 kN/m  # K4
  lateral_stiffness: 15.4 kN/m        # K5
  lateral_softening: 100              # K6, with DR in metres
  lateral_softening_exponent: 1.95    # K7
  spacing: 1 deg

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
