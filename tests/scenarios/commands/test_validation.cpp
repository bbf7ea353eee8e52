// The validation claims (scenarios/validation.h) and `offroad validate`: the committed report
// docs/validation.md must say what a fresh run says (pass/fail per claim, one row per claim), and
// the command writes the report with its figures, exit status 0 even with failing claims.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/scenarios/command.h"
#include "scenarios/commands/validation.h"
#include "scenarios/commands/validation_report.h"

using offroad::scenarios::Claim;
using offroad::scenarios::ClaimOutcome;
using offroad::scenarios::ClaimResult;
using offroad::scenarios::validation_claims;
using offroad::testing::read_text;
using offroad::testing::run_offroad;
using offroad::testing::scratch_dir;
namespace fs = std::filesystem;

namespace {

// One row of a report table, read back from the markdown.
struct ReportRow {
  std::vector<std::string> cells;  // id, reference, claim, measured, expected, tolerance, result
  bool pass = false;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

// Cells of a markdown table line "| a | b \| c | d |", with escaped bars kept as text.
std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {  // skip the leading '|'
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

// The claim rows of every table of a report, by id. Throws on a malformed or repeated row.
std::map<std::string, ReportRow> parse_report(const std::string& markdown) {
  std::map<std::string, ReportRow> rows;
  std::istringstream in(markdown);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| ", 0) != 0 && line.rfind("|---", 0) != 0) continue;
    const std::vector<std::string> cells = split_row(line);
    if (cells.empty() || cells[0] == "id" || cells[0].rfind("---", 0) == 0) continue;
    if (cells.size() != 7) throw std::runtime_error("row with " + std::to_string(cells.size()) + " cells: " + line);
    ReportRow r{cells, false};
    if (cells[6] == "pass") r.pass = true;
    else if (cells[6] != "**fail**") throw std::runtime_error("result neither pass nor **fail**: " + line);
    if (!rows.emplace(cells[0], r).second) throw std::runtime_error("id twice: " + cells[0]);
  }
  return rows;
}

// Every claim run once for the whole test program (the run costs about 1.5 s, 0.6 s of it the tractor claims).
const std::vector<ClaimResult>& fresh_results() {
  static const std::vector<ClaimResult> results = offroad::scenarios::run_validation_claims();
  return results;
}

const fs::path kCommittedReport = fs::path(OFFROAD_SOURCE_DIR) / "docs" / "validation.md";

}  // namespace

TEST(Validation, ClaimsAreCompleteWithUniqueFileSafeIds) {
  std::set<std::string> ids;
  for (const Claim& c : validation_claims()) {
    const std::string id(c.id);
    EXPECT_TRUE(ids.insert(id).second) << "id twice: " << id;
    EXPECT_FALSE(id.empty());
    for (char ch : id) EXPECT_TRUE(std::islower(ch) || std::isdigit(ch) || ch == '-' || ch == '.') << id;
    EXPECT_FALSE(c.reference.empty()) << id;
    EXPECT_FALSE(c.statement.empty()) << id;
    EXPECT_FALSE(c.tolerance.empty()) << id;
    EXPECT_NE(c.run, nullptr) << id;
  }
  EXPECT_GE(ids.size(), 30u);  // the list of the brief: closed forms, figure trends, hard ground
}

TEST(Validation, EveryClaimRunsToAnOutcomeWithValues) {
  for (const ClaimResult& r : fresh_results()) {
    EXPECT_EQ(r.outcome.measured.rfind("error: ", 0), std::string::npos) << r.claim->id << ": " << r.outcome.measured;
    EXPECT_FALSE(r.outcome.expected.empty()) << r.claim->id;
    for (const auto& panel : r.outcome.plot)
      for (const auto& s : panel.series) EXPECT_FALSE(s.points.empty()) << r.claim->id << ": " << s.title;
  }
}

// The committed report is regenerated (`offroad validate --out docs`) whenever a claim's verdict
// changes; this test is what says so.
TEST(Validation, CommittedReportHasTheFreshPassFailOfEveryClaim) {
  ASSERT_TRUE(fs::exists(kCommittedReport)) << kCommittedReport;
  const std::map<std::string, ReportRow> committed = parse_report(read_text(kCommittedReport));
  std::set<std::string> claimed;
  for (const ClaimResult& r : fresh_results()) {
    const std::string id(r.claim->id);
    claimed.insert(id);
    const auto it = committed.find(id);
    if (it == committed.end()) {
      ADD_FAILURE() << "claim " << id << " has no row in docs/validation.md (regenerate: offroad validate --out docs)";
      continue;
    }
    EXPECT_EQ(it->second.pass, r.outcome.pass)
        << id << ": committed " << (it->second.pass ? "pass" : "fail") << ", fresh run "
        << (r.outcome.pass ? "pass" : "fail") << " (measured now: " << r.outcome.measured
        << "; committed: " << it->second.cells[3] << "); regenerate with offroad validate --out docs";
  }
  for (const auto& [id, row] : committed)
    EXPECT_TRUE(claimed.count(id)) << "docs/validation.md has a row " << id << " that no claim makes";
}

TEST(Validation, CommittedReportLinksFiguresThatExist) {
  const std::string text = read_text(kCommittedReport);
  int links = 0;
  for (std::size_t pos = 0; (pos = text.find("](validation/", pos)) != std::string::npos; ++pos) {
    const std::size_t end = text.find(')', pos);
    ASSERT_NE(end, std::string::npos);
    const std::string rel = text.substr(pos + 2, end - pos - 2);
    EXPECT_TRUE(fs::exists(kCommittedReport.parent_path() / rel)) << rel;
    ++links;
  }
  EXPECT_GT(links, 0);
}

TEST(Validation, ReportTableReadsBackAsTheOutcomes) {
  // The renderer's table, parsed by this file's independent reader: every claim once, its
  // verdict, and its measured text intact (escaped bars included).
  const std::string md = offroad::scenarios::validation_markdown(fresh_results(), "validation");
  const std::map<std::string, ReportRow> rows = parse_report(md);
  ASSERT_EQ(rows.size(), fresh_results().size());
  for (const ClaimResult& r : fresh_results()) {
    const ReportRow& row = rows.at(std::string(r.claim->id));
    EXPECT_EQ(row.pass, r.outcome.pass) << r.claim->id;
    EXPECT_EQ(row.cells[3], r.outcome.measured) << r.claim->id;
    EXPECT_EQ(row.cells[5], std::string(r.claim->tolerance)) << r.claim->id;
    const bool linked = row.cells[2].find("(validation/" + std::string(r.claim->id) + ".png)") != std::string::npos;
    EXPECT_EQ(linked, !r.outcome.plot.empty()) << r.claim->id;
  }
}

TEST(Validation, AClaimThatThrowsIsReportedAsAFailure) {
  const Claim broken{"broken", offroad::scenarios::ClaimSection::tyre_trends, "none", "throws", "none",
                     []() -> ClaimOutcome { throw std::runtime_error("no such soil"); }};
  const ClaimOutcome out = offroad::scenarios::run_claim(broken);
  EXPECT_FALSE(out.pass);
  EXPECT_EQ(out.measured, "error: no such soil");
}

TEST(Validation, MarkdownCellEscapesBarsAndLineBreaks) {
  EXPECT_EQ(offroad::scenarios::markdown_cell("|Fx| a\nb"), "\\|Fx\\| a b");
}

TEST(ValidateCommand, WritesTheReportAndItsFiguresAndExitsZeroWithFailingClaims) {
  const fs::path dir = scratch_dir("validate");
  const fs::path out = dir / "report";  // not there yet: the command creates it
  const auto r = run_offroad("validate --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const std::string md = read_text(out / "validation.md");
  const std::map<std::string, ReportRow> rows = parse_report(md);
  EXPECT_EQ(rows.size(), validation_claims().size());
  int figures = 0;
  for (const ClaimResult& res : fresh_results()) {
    const std::string id(res.claim->id);
    ASSERT_TRUE(rows.count(id)) << id;
    EXPECT_EQ(rows.at(id).pass, res.outcome.pass) << id;  // same code, same verdict
    const fs::path png = out / "validation" / (id + ".png");
    if (res.outcome.plot.empty()) {
      EXPECT_FALSE(fs::exists(png)) << id;
      continue;
    }
    ++figures;
    ASSERT_TRUE(fs::exists(png)) << id;
    std::ifstream in(png, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << id;
  }
  EXPECT_GT(figures, 0);
  // Today several claims fail (the spoke tyre's hard-ground calibration), so the exit status 0
  // above is the rule "failing claims are findings, reported, not errors" at work.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(ValidateCommand, OutThatIsAFileIsBadInput) {
  const fs::path dir = scratch_dir("validate-bad-out");
  const fs::path file = dir / "a-file";
  offroad::testing::write_text(file, "not a folder\n");
  const auto r = run_offroad("validate --out '" + file.string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "offroad: error: --out = '" + file.string() + "': exists and is not a folder (a file)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(read_text(file), "not a folder\n");
}

TEST(ValidateCommand, OutBelowAFileIsBadInputAndNothingIsWritten) {
  const fs::path dir = scratch_dir("validate-below-file");
  const fs::path file = dir / "a-file";
  offroad::testing::write_text(file, "x\n");
  const fs::path out = file / "report";
  const auto r = run_offroad("validate --out '" + out.string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err, "offroad: error: --out = '" + out.string() + "': '" + file.string() + "' is not a folder\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(offroad::testing::entries_under(dir), std::set<std::string>{"a-file"});
}
