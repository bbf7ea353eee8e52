// The tyre file's field list (tyre/tyre_spec_fields.h): well formed, its defaults those of
// TyreSpec, and the spoke models' rules its spoke.* rules.
#include "tyre/tyre_spec_fields.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/support/field_checks.h"

namespace offroad::tyre {
namespace {

TEST(TyreSpecFields, ListIsWellFormed) { test::expect_well_formed(kTyreSpecFields, TyreSpec{}); }

TEST(TyreSpecFields, EveryMemberOfTheSpecIsListed) {
  // name, 12 numbers of the tyre, 5 empirical constants, 7 spoke parameters, 8 model choices:
  // the members of TyreSpec and its sections (tyre_spec.h); the two free-text keys keep nothing.
  int kept = 0;
  for (const Field<TyreSpec>& f : kTyreSpecFields.fields) kept += f.at.number != nullptr || f.at.text != nullptr;
  EXPECT_EQ(kept, 1 + 12 + 5 + 7 + 8);
}

TEST(TyreSpecFields, SpokeStiffnessIsCheckedByTheSpokeRules) {
  EXPECT_NO_THROW(require_spoke_stiffness(SpokeStiffness{}, "test"));
  SpokeStiffness k;
  k.lateral_softening = -1.0;
  try {
    require_spoke_stiffness(k, "test");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "test: spoke.lateral_softening (K6) = -1: must be >= 0");
  }
}

}  // namespace
}  // namespace offroad::tyre
