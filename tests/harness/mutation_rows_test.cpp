// The nightly's mutation score as rows: a stand-in script writes the summary the real
// tools/mutation-check writes (its format), and a script that writes nothing gives a failed row.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness/history/mutation_rows.h"

namespace demcheck {
namespace {

namespace fs = std::filesystem;

std::string script(const fs::path& dir, const std::string& body) {
  fs::create_directories(dir);
  const fs::path path = dir / "mutation-check";
  std::ofstream(path) << "#!/bin/sh\n" << body;
  fs::permissions(path, fs::perms::owner_all);
  return path.string();
}

TEST(MutationRows, EachDefectAndTheScoreBecomeRows) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mutation_rows_ok";
  const std::string s = script(dir, R"sh(# --out DIR ...
mkdir -p "$2"
cat > "$2/mutation.json" <<'JSON'
{"commit": "abc", "defects": [
 {"id": "01", "name": "hertz-stiffness", "description": "k_n 2/3", "status": "caught"},
 {"id": "02", "name": "dmt-linear", "description": "R for sqrt(R)", "status": "not-caught"}],
 "score": {"caught": 1, "total": 2}}
JSON
)sh");
  const std::vector<Row> rows = mutation_rows(s, {}, (dir / "out").string(), 60.0);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].case_label, "01 hertz-stiffness");
  EXPECT_EQ(rows[0].status, "pass");
  EXPECT_EQ(rows[1].status, "fail");
  EXPECT_EQ(rows[1].value, 0.0);
  EXPECT_EQ(rows[2].case_label, "score");
  EXPECT_EQ(rows[2].value, 1.0);
  EXPECT_EQ(rows[2].expected, 2.0);
  EXPECT_EQ(rows[2].status, "fail");
  for (const Row& r : rows) EXPECT_EQ(r.test, "mutation");
}

TEST(MutationRows, NoSummaryIsAFailedRowNamingTheLog) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mutation_rows_none";
  const std::string s = script(dir, "exit 3\n");
  const std::vector<Row> rows = mutation_rows(s, {}, (dir / "out").string(), 60.0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].status, "failed");
  EXPECT_NE(rows[0].note.find("mutation.json"), std::string::npos);
}

}  // namespace
}  // namespace demcheck
