// The field descriptor (tyre/field.h): ranges, the accessors made from paths of members, lookups by
// dotted key, and the constructors' messages.
#include "tyre/field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "tyre/tyre_spec_fields.h"

namespace offroad::tyre {
namespace {

TEST(Range, BoundsOpenAndClosedAndNaN) {
  EXPECT_TRUE(Range::any().holds(-1e300));
  EXPECT_FALSE(Range::positive().holds(0.0));
  EXPECT_TRUE(Range::positive().holds(1e-300));
  EXPECT_TRUE(Range::non_negative().holds(0.0));
  EXPECT_FALSE(Range::non_negative().holds(-1e-300));
  const Range half_open = Range::between(0.0, 1.0, true, false);
  EXPECT_TRUE(half_open.holds(0.0));
  EXPECT_FALSE(half_open.holds(1.0));
  EXPECT_FALSE(Range::between(0.0, 1.0, false, true).holds(0.0));
  EXPECT_FALSE(Range::positive().holds(std::nan("")));
  EXPECT_FALSE(Range::between(0.0, 1.0).holds(std::nan("")));
}

TEST(Range, TextInSiNumbers) {
  EXPECT_EQ(range_text_si(Range::positive()), "must be > 0");
  EXPECT_EQ(range_text_si(Range::non_negative()), "must be >= 0");
  EXPECT_EQ(range_text_si(Range::between(0.0, 3.0, false, true)), "must be in (0, 3]");
  EXPECT_EQ(range_text_si(Range::between(0.9, 1.2)), "must be in [0.9, 1.2]");
}

TEST(Field, NestedMembersAreReachedAndKeysAreDotted) {
  const Field<TyreSpec>& spacing = tyre_spec_field("spoke.spacing");
  static_assert(tyre_spec_field("spoke.spacing").key == "spacing");
  static_assert(tyre_spec_field("models.schwanghart.strip_count").section == "models.schwanghart");
  EXPECT_EQ(spacing.dotted(), "spoke.spacing");
  EXPECT_TRUE(spacing.is("spoke.spacing"));
  EXPECT_FALSE(spacing.is("spacing"));
  EXPECT_FALSE(spacing.is("spoke.spacingx"));
  TyreSpec t;
  spacing.at.set_number(t, 0.05);
  EXPECT_EQ(t.spoke.spacing_rad, 0.05);
  EXPECT_EQ(spacing.at.number(t), 0.05);
  const Field<TyreSpec>& law = tyre_spec_field("models.grecenko.shear_law");
  law.at.set_number(t, static_cast<int>(ShearLaw::bilinear));
  EXPECT_EQ(t.models.grecenko_shear_law, ShearLaw::bilinear);
  const Field<TyreSpec>& sidewall = tyre_spec_field("models.schwanghart.sidewall");
  sidewall.at.set_number(t, 0.0);
  EXPECT_FALSE(t.models.schwanghart_sidewall);
  EXPECT_EQ(find_field(kTyreSpecFields.fields, "spoke.nothing"), nullptr);
}

TEST(Field, ConstructorMessageNamesWhoKeySymbolValueAndRule) {
  try {
    require(tyre_spec_field("spoke.radial_force_max"), -1.0, "spoke model");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "spoke model: spoke.radial_force_max (K1) = -1: must be > 0");
  }
  EXPECT_NO_THROW(require(tyre_spec_field("spoke.radial_force_max"), 1.0, "spoke model"));
}

TEST(Field, CheckFieldsAppliesRangesAndConstraints) {
  TyreSpec t;
  EXPECT_NO_THROW(check_fields(kTyreSpecFields, t, "tyre"));
  t.contact_length_m = 2.0 * t.unloaded_radius_m;
  try {
    check_fields(kTyreSpecFields, t, "tyre");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "tyre: contact_length (l) = 0.84: must be shorter than the diameter");
  }
  t = TyreSpec{};
  t.models.extended_strip_count = 0;
  EXPECT_THROW(check_fields(kTyreSpecFields, t, "tyre"), std::invalid_argument);
}

}  // namespace
}  // namespace offroad::tyre
