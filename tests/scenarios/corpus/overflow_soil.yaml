kind: soil
name: overflow-soil
cohesion: 1e308 MPa
friction_angle: 29 deg
shear_deformation_modulus: 25 mm
sinkage_exponent: 0.9
cohesive_modulus: 1 kN/m^1.9
frictional_modulus: 1 MN/m^2.9
