// The tractor file's field list (vehicle/tractor_spec_fields.h): well formed, and the Tractor's
// constructor refuses what the file's rules refuse, at the same bounds, before it builds anything.
#include "vehicle/tractor_spec_fields.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/support/field_checks.h"
#include "tests/vehicle/vehicle_test_support.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/tractor.h"

using namespace offroad;

TEST(TractorSpecFields, ListIsWellFormed) { test::expect_well_formed(vehicle::kTractorSpecFields, vehicle::TractorSpec{}); }

TEST(TractorSpecFields, TheFrontAndRearAxlesShareOneListOfKeys) {
  for (const char* key : {"tyre", "tyre_model", "tyre_map", "track", "wheel_inertia", "tyre_vertical_damping_ratio"}) {
    const tyre::Field<vehicle::TractorSpec>* front = tyre::find_field(vehicle::kTractorSpecFields.fields, std::string("front.") + key);
    const tyre::Field<vehicle::TractorSpec>* rear = tyre::find_field(vehicle::kTractorSpecFields.fields, std::string("rear.") + key);
    ASSERT_TRUE(front != nullptr && rear != nullptr) << key;
    EXPECT_EQ(front->range.kind, rear->range.kind) << key;
    EXPECT_EQ(front->range.hi, rear->range.hi) << key;
  }
}

// Every bound of every tractor field, the nearest value outside it on the shipped default (a bound
// that is another field's value taken from the same spec): the constructor throws naming the key.
// So do a tyre outside its file's rules and a spec without a forward gear.
TEST(TractorSpecFields, TheTractorRefusesWhatTheFileRefuses) {
  const scenarios::TractorWithTyres& base = test::default_tractor();
  const sim::Terrain flat = sim::Terrain::flat({test::shipped_soil("sandy-loam-table-4.1")});
  auto refused = [&](const vehicle::TractorSpec& spec, const tyre::TyreSpec& front, const std::string& label) {
    sim::World world{sim::WorldParams{}};
    try {
      vehicle::Tractor t(world, flat, spec, front, base.rear_tyre);
      ADD_FAILURE() << label << ": built";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(label), std::string::npos) << e.what();
    }
  };
  int probes = 0;
  for (const tyre::Field<vehicle::TractorSpec>& f : vehicle::kTractorSpecFields.fields) {
    if (f.at.type != tyre::FieldType::quantity && f.at.type != tyre::FieldType::list) continue;
    for (const test::BoundProbe& p : test::bound_probes(tyre::range_of(vehicle::kTractorSpecFields, f, base.tractor))) {
      if (p.allowed) continue;
      vehicle::TractorSpec spec = base.tractor;
      if (f.at.type == tyre::FieldType::list) f.at.set_list(spec, {p.value});
      else f.at.set_number(spec, p.value);
      refused(spec, base.front_tyre, "Tractor: " + tyre::label_of(f) + " = ");
      ++probes;
    }
  }
  EXPECT_EQ(probes, 72);  // as many as the loader's test refuses (tests/scenarios/spec/test_field_reader.cpp)
  vehicle::TractorSpec no_gears = base.tractor;
  no_gears.driveline.forward_ratios.clear();
  refused(no_gears, base.front_tyre, "Tractor: driveline.forward_ratios");
  tyre::TyreSpec bad_tyre = base.front_tyre;
  bad_tyre.rated_load_N = 0.0;
  refused(base.tractor, bad_tyre, "Tractor: front tyre: rated_load (W) = 0: must be > 0");
}

// The Driveline, made from a DrivelineSpec alone, checks it with the tractor file's driveline.*
// rules: no forward gear, and the nearest efficiency outside (0, 1], are refused naming the key.
TEST(TractorSpecFields, TheDrivelineChecksItsSpecWithTheDrivelineRules) {
  EXPECT_NO_THROW(vehicle::Driveline(vehicle::DrivelineSpec{}));
  vehicle::DrivelineSpec no_gears;
  no_gears.forward_ratios.clear();
  try {
    vehicle::Driveline d(no_gears);
    ADD_FAILURE() << "built";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "Driveline: driveline.forward_ratios: at least one forward gear is needed");
  }
  for (const test::BoundProbe& p : test::bound_probes(vehicle::tractor_spec_field("driveline.efficiency").range)) {
    vehicle::DrivelineSpec spec;
    spec.efficiency = p.value;
    if (p.allowed) {
      EXPECT_NO_THROW(vehicle::Driveline{spec}) << p.value;
    } else {
      EXPECT_THROW(vehicle::Driveline{spec}, std::invalid_argument) << p.value;
    }
  }
}
