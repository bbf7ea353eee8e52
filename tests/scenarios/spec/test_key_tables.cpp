// The key tables of docs/scenarios.md are the field lists' (scenarios/spec/key_tables.h): the
// committed page holds each kind's fresh table, one row per listed key.
#include "scenarios/spec/key_tables.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/scenarios/command.h"
#include "tyre/soil_fields.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/tractor_spec_fields.h"
#include "vehicle/trailer_spec_fields.h"

using namespace offroad;
using offroad::testing::read_text;

namespace {

int rows(const std::string& table) {
  int n = 0;
  for (std::size_t at = table.find("\n| "); at != std::string::npos; at = table.find("\n| ", at + 1)) ++n;
  return n;  // the lines after the first that start a row: the separator starts with "|-"
}

}  // namespace

TEST(KeyTables, TheCommittedDocsHoldTheTablesOfTheLists) {
  const std::string doc = read_text(std::string(OFFROAD_SOURCE_DIR) + "/docs/scenarios.md");
  const std::pair<const char*, std::string> tables[] = {
      {"soil", scenarios::soil_key_table()}, {"tyre", scenarios::tyre_key_table()}, {"tractor", scenarios::tractor_key_table()},
      {"trailer", scenarios::trailer_key_table()}};
  for (const auto& [kind, table] : tables)
    EXPECT_NE(doc.find(scenarios::key_table_begin(kind) + "\n" + table + std::string(scenarios::kKeyTableEnd)), std::string::npos)
        << kind << ": the docs differ from the list; run build/bin/offroad-key-tables docs/scenarios.md";
  EXPECT_EQ(scenarios::with_fresh_key_tables(doc), doc);
}

TEST(KeyTables, OneRowPerListedKeyWithItsRule) {
  EXPECT_EQ(rows(scenarios::soil_key_table()), static_cast<int>(tyre::kSoilFields.fields.size()));
  EXPECT_EQ(rows(scenarios::tyre_key_table()), static_cast<int>(tyre::kTyreSpecFields.fields.size()));
  EXPECT_EQ(rows(scenarios::tractor_key_table()), static_cast<int>(vehicle::kTractorSpecFields.fields.size()));
  EXPECT_EQ(rows(scenarios::trailer_key_table()), static_cast<int>(vehicle::kTrailerSpecFields.fields.size()));
  // Rows written out from the lists as they stand.
  const std::string tyre = scenarios::tyre_key_table();
  EXPECT_NE(tyre.find("| spoke.spacing | `rad` | 1.5 deg | [0.18 deg, 10 deg] | d theta, section 5.3 | "), std::string::npos);
  EXPECT_NE(tyre.find("| contact_length | `m` | required | > 0 m; shorter than the diameter | l, Table 4.1 | "), std::string::npos);
  EXPECT_NE(tyre.find("| longitudinal_relaxation_length | `m` | = 0.5 x relaxation_length | > 0 m | l_r, eq. 2.13 | "),
            std::string::npos);
  const std::string soil = scenarios::soil_key_table();
  EXPECT_NE(soil.find("| shear_deformation_modulus | `m` | required; 0.001 m (hard) | > 0 m | K, eq. 2.15 / 3.1 | "),
            std::string::npos);
  EXPECT_NE(soil.find("| cohesive_modulus | `N/m^(n+1)` | required (soft) | >= 0 | K_c, eq. 3.2 | "), std::string::npos);
  const std::string tractor = scenarios::tractor_key_table();
  EXPECT_NE(tractor.find("| cg_ahead_of_rear_axle | `m` | 0.8128 m | (0 m, wheelbase) | b | "), std::string::npos);
  EXPECT_NE(tractor.find("| rear.track | `m` | 1.6 m | > 0 m |  | "), std::string::npos);
}

TEST(KeyTables, AStaleTableIsReplacedAndTheRestKept) {
  const std::string begin = scenarios::key_table_begin("tyre");
  const std::string end(scenarios::kKeyTableEnd);
  const std::string stale = "intro\n" + begin + "\n| old | table |\n" + end + "\nafter\n";
  EXPECT_EQ(scenarios::with_fresh_key_tables(stale), "intro\n" + begin + "\n" + scenarios::tyre_key_table() + end + "\nafter\n");
  EXPECT_EQ(scenarios::with_fresh_key_tables("no tables\n"), "no tables\n");
  EXPECT_THROW(scenarios::with_fresh_key_tables(begin + "\n| unended |\n"), std::runtime_error);
}
