// Choices a model offers where the seed gives alternatives (shear law, pressure distribution,
// combination rule). They live in the tyre description (section `models:` of a tyre file) so that
// one file states everything a run used.
#pragma once

namespace offroad::tyre {

enum class ShearLaw {
  exponential,  // tau = tau_max (1 - exp(-j/K)), eq. 2.15
  bilinear,     // tau = tau_max min(j/K, 1), eq. 2.25
};

enum class PressureDistribution {
  constant,   // sigma = W / (b l)
  parabolic,  // sigma = 6 W/(b l) (lambda/l)(1 - lambda/l): zero at both ends, mean W/(b l)
};

enum class EllipseCombination {
  friction_ellipse,  // eq. 2.11: LFCmax = LFC'max sqrt(1 - (COT/COTmax)^2)
  krick_linear,      // eq. 2.10: Fy = (1 - C_T Fx) C_alpha alpha, small variations of Fx only
};

enum class MobilityFit {
  none,                 // LFC'max and B as given
  gee_clough,           // eq. 2.5 / 2.6
  mcallister_crossply,  // eq. 2.7 / 2.8
  mcallister_radial,    // eq. 2.9 (slope only; LFC'max as given)
};

struct ModelOptions {
  ShearLaw grecenko_shear_law = ShearLaw::exponential;
  PressureDistribution schwanghart_pressure = PressureDistribution::parabolic;
  ShearLaw schwanghart_shear_law = ShearLaw::exponential;
  bool schwanghart_sidewall = true;       // add the passive sidewall force of eq. 2.54
  int schwanghart_strip_count = 100;      // in [1, 10000]
  int extended_strip_count = 100;         // in [1, 10000] (section 4.3: "more than 100 points")
  EllipseCombination empirical_combination = EllipseCombination::friction_ellipse;
  MobilityFit empirical_mobility_fit = MobilityFit::none;
};

}  // namespace offroad::tyre
