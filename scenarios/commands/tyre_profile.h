// Per-spoke profiles along the contact patch (`offroad tyre --profile`), for the models that have
// them (spoke, simple): the seed's Fig. 3.13 / 5.12 (sinkage and radial deflection), 5.13 (spoke
// forces) and 5.10 / 5.11 (tyre deflection and soil displacement).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/commands/tyre_plots.h"
#include "tyre/spoke_profile.h"
#include "tyre/tyre_model.h"

namespace offroad::scenarios {

struct ContactProfile {
  tyre::TyreForces forces;
  std::vector<tyre::SpokeSample> spokes;  // front to rear
};

// Empty when the model has no per-spoke profile. `static_tyre`: lowered onto the soil, not rolling
// (slip and slip angle are then ignored).
std::optional<ContactProfile> contact_profile(const tyre::TyreModel& model, const tyre::OperatingPoint& op,
                                              bool static_tyre);

inline constexpr std::string_view kProfileCsvHeader =
    "x_m,theta_deg,fx_N,fy_N,fz_N,fg_N,fs_N,eta_x_m,eta_y_m,radial_deflection_m,jx_m,jy_m,j_m,sinkage_m";

void write_profile_csv(std::ostream& out, const std::vector<tyre::SpokeSample>& spokes);

// The gnuplot script (with @OUTPUT@) of a profile; `condition` describes the operating point.
std::string profile_plot_script(const ContactProfile& profile, const PlotLabels& labels, const std::string& condition);

}  // namespace offroad::scenarios
