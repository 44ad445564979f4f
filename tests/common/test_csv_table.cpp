// The CSV reader of run folders: header and rows, numbers only where a cell holds a finite number,
// blank lines and carriage returns ignored, and the errors naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/csv_table.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string p = (fs::temp_directory_path() / ("usc_csv_" + name + "_" + std::to_string(::getpid()))).string();
  write_file_atomic(p, content);
  return p;
}

TEST(CsvTable, HeaderRowsAndNumbers) {
  const std::string f = temp_file("ok", "A,B,C\r\n1,,x\r\n\n2.5,nan,1e3\n3,4\n");
  const CsvTable t = read_csv(f);
  EXPECT_EQ(t.file, f);
  EXPECT_EQ(t.header, (std::vector<std::string>{"A", "B", "C"}));
  ASSERT_EQ(t.rows.size(), 3u);  // the blank line is not a row
  EXPECT_EQ(t.column("C"), 2);
  double v = 0;
  EXPECT_TRUE(t.number(0, 0, v));
  EXPECT_EQ(v, 1.0);
  EXPECT_FALSE(t.number(0, 1, v));  // empty cell
  EXPECT_FALSE(t.number(0, 2, v));  // not a number
  EXPECT_TRUE(t.number(1, 2, v));
  EXPECT_EQ(v, 1000.0);
  EXPECT_FALSE(t.number(1, 1, v));  // not finite
  EXPECT_FALSE(t.number(2, 2, v));  // a short row
  EXPECT_FALSE(t.number(9, 0, v));  // no such row
  fs::remove(f);
}

TEST(CsvTable, ErrorsNameTheFile) {
  const std::string missing = (fs::temp_directory_path() / "usc_csv_no_such_file.csv").string();
  try {
    read_csv(missing);
    FAIL();
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": cannot open", 0), 0u) << e.what();
  }
  const std::string empty = temp_file("empty", "");
  EXPECT_THROW(read_csv(empty), UscError);
  const std::string f = temp_file("cols", "A,B\n1,2\n");
  try {
    read_csv(f).column("Z");
    FAIL();
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()), f + ": column Z missing");
  }
  fs::remove(empty);
  fs::remove(f);
}

}  // namespace
}  // namespace usc
