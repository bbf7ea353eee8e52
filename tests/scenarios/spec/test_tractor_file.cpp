// The shipped tractor file: it loads, agrees with TractorSpec's defaults, and bad input fails
// with one line naming file, key, value and rule.
#include "scenarios/spec/tractor_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "scenarios/spec/parameter_files.h"

using namespace offroad;

TEST(TractorFile, ShippedDefaultAgreesWithTheSpecDefaults) {
  const scenarios::TractorWithTyres t = scenarios::load_tractor_with_tyres("default-2wd");
  const vehicle::TractorSpec d;
  const vehicle::TractorSpec& f = t.tractor;
  constexpr double kRel = 1e-3;  // the file writes rpm and deg with 4 digits
  auto near = [&](double a, double b) { return std::abs(a - b) <= kRel * std::abs(b) + 1e-12; };
  EXPECT_EQ(f.name, d.name);
  EXPECT_TRUE(near(f.mass_kg, d.mass_kg));
  EXPECT_TRUE(near(f.wheelbase_m, d.wheelbase_m));
  EXPECT_TRUE(near(f.cg_ahead_of_rear_axle_m, d.cg_ahead_of_rear_axle_m));
  EXPECT_TRUE(near(f.cg_height_m, d.cg_height_m));
  EXPECT_TRUE(near(f.roll_inertia_kg_m2, d.roll_inertia_kg_m2));
  EXPECT_TRUE(near(f.yaw_inertia_kg_m2, d.yaw_inertia_kg_m2));
  EXPECT_TRUE(near(f.front.track_m, d.front.track_m));
  EXPECT_TRUE(near(f.rear.track_m, d.rear.track_m));
  EXPECT_TRUE(near(f.rear.wheel_inertia_kg_m2, d.rear.wheel_inertia_kg_m2));
  EXPECT_TRUE(near(f.front_axle.pivot_height_m, d.front_axle.pivot_height_m));
  EXPECT_TRUE(near(f.front_axle.oscillation_stop_rad, d.front_axle.oscillation_stop_rad));
  EXPECT_TRUE(near(f.driveline.engine.rated_speed_radps, d.driveline.engine.rated_speed_radps));
  EXPECT_TRUE(near(f.driveline.engine.clutch_slip_speed_radps, d.driveline.engine.clutch_slip_speed_radps));
  EXPECT_EQ(f.driveline.forward_ratios, d.driveline.forward_ratios);
  EXPECT_EQ(f.driveline.reverse_ratios, d.driveline.reverse_ratios);
  EXPECT_TRUE(near(f.driveline.brakes.parking_brake_torque_Nm, d.driveline.brakes.parking_brake_torque_Nm));
  EXPECT_TRUE(near(f.steering.max_rate_radps, d.steering.max_rate_radps));
  EXPECT_TRUE(near(f.hitch_x_m, d.hitch_x_m));
  EXPECT_EQ(t.front_tyre.name, "7.50x18-table-4.1");
  EXPECT_EQ(t.rear_tyre.name, "13.6-38-estimate");
  EXPECT_NEAR(t.rear_tyre.unloaded_radius_m, 0.775, 1e-12);
}

TEST(TractorFile, UnknownKeysAndBadValuesAreOneLineErrors) {
  const std::string path = ::testing::TempDir() + "bad-tractor.yaml";
  // The loader's message for a tractor file of that text ("" when it loads).
  auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      scenarios::load_tractor(path);
    } catch (const scenarios::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("kind: tractor\nname: x\nmass: -3 t\n"), path + ":3:7: error: mass = '-3 t': must be > 0 kg");
  const std::string unknown_key = error_of("kind: tractor\nname: x\nfront:\n  trak: 1.5 m\n");
  EXPECT_NE(unknown_key.find("trak"), std::string::npos) << unknown_key;
  std::remove(path.c_str());
}

// The tyre model is parsed when the file is read: an unknown one is refused at its place in the
// file, not when a run builds the tractor.
TEST(TractorFile, AnUnknownTyreModelIsRefusedAtItsPosition) {
  const std::string path = ::testing::TempDir() + "bad-model-tractor.yaml";
  std::ofstream(path) << "kind: tractor\nname: x\nrear:\n  tyre_model: spok\n";
  try {
    scenarios::load_tractor(path);
    ADD_FAILURE() << "loaded";
  } catch (const scenarios::InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":4:15: error: rear.tyre_model = 'spok': must be one of empirical, grecenko, "
                                            "schwanghart, jurkat-brady, extended, simple, spoke, \"\"");
  }
  std::remove(path.c_str());
}

// default-mfwd.yaml is default-2wd.yaml with the front drive: the two documents, read as YAML, are
// the same tree once the name, the description and the two front-drive keys are set aside, so the
// copy cannot drift from the default it stands beside.
TEST(TractorFile, ShippedMfwdIsTheDefaultWithFrontDriveAndALead) {
  auto tree_without_front_drive = [](const std::string& name) {
    YAML::Node doc = YAML::LoadFile(scenarios::resolve_parameter_file(name, "tractor"));
    doc.remove("name");
    doc.remove("description");
    YAML::Node driveline = doc["driveline"];
    driveline.remove("front_drive_available");
    driveline.remove("front_lead");
    YAML::Emitter out;
    out << doc;
    return std::string(out.c_str());
  };
  EXPECT_EQ(tree_without_front_drive("default-mfwd"), tree_without_front_drive("default-2wd"));

  const vehicle::TractorSpec mfwd = scenarios::load_tractor("default-mfwd");
  EXPECT_EQ(mfwd.name, "default-mfwd");
  EXPECT_TRUE(mfwd.driveline.front_drive_available);
  EXPECT_DOUBLE_EQ(mfwd.driveline.front_lead, 1.03);
  EXPECT_FALSE(scenarios::load_tractor("default-2wd").driveline.front_drive_available);
}
