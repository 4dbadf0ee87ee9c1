// Run summary JSON: exact document, RFC 8259 string escaping, non-finite numbers as null.
#include "ryushi/io/run_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ryushi/core/error.hpp"
#include "unit/io_output/test_support.hpp"

namespace ryushi::io {
namespace {

TEST(RunSummary, StringsAreEscaped) {
  EXPECT_EQ(json_quote("plain"), "\"plain\"");
  EXPECT_EQ(json_quote("a\"b"), "\"a\\\"b\"");
  EXPECT_EQ(json_quote("C:\\cases\\dam"), "\"C:\\\\cases\\\\dam\"");
  EXPECT_EQ(json_quote("line1\nline2\r\tend"), "\"line1\\nline2\\r\\tend\"");
  EXPECT_EQ(json_quote(std::string("\x01\x1f\b\f", 4)), "\"\\u0001\\u001f\\b\\f\"");
  EXPECT_EQ(json_quote("\u00e9t\u00e9 \u6c34"), "\"\u00e9t\u00e9 \u6c34\"");  // UTF-8 passes through
  EXPECT_EQ(json_quote(std::string("a\0b", 3)), "\"a\\u0000b\"");
}

TEST(RunSummary, NumbersRoundTripAndNonFiniteIsNull) {
  EXPECT_EQ(json_number(3.0), "3");
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::strtod(json_number(5e-324).c_str(), nullptr), 5e-324);
  EXPECT_EQ(json_number(std::nan("")), "null");
  EXPECT_EQ(json_number(-std::numeric_limits<double>::infinity()), "null");
}

RunSummary example() {
  RunSummary s;
  s.case_file = "cases/dam \"break\"/case.toml";
  s.case_name = "dam_break";
  s.version = "0.1.0";
  s.wall_time_s = 12.25;
  s.simulated_time = 0.1 + 0.2;
  s.steps = 4000;
  s.particles = 12345678901L;
  s.statistics = {{"pressure_iterations_max", 87}, {"residual_max", 1e-9}, {"bad", std::nan("")}};
  s.info = {{"note", "two\nlines\\"}, {"solver", "mps"}};
  return s;
}

TEST(RunSummary, DocumentIsExact) {
  const std::string expected =
      "{\n"
      "  \"status\": \"done\",\n"
      "  \"case_file\": \"cases/dam \\\"break\\\"/case.toml\",\n"
      "  \"case_name\": \"dam_break\",\n"
      "  \"version\": \"0.1.0\",\n"
      "  \"wall_time_s\": 12.25,\n"
      "  \"simulated_time\": 0.30000000000000004,\n"
      "  \"steps\": 4000,\n"
      "  \"particles\": 12345678901,\n"
      "  \"statistics\": {\n"
      "    \"bad\": null,\n"
      "    \"pressure_iterations_max\": 87,\n"
      "    \"residual_max\": 1e-09\n"
      "  },\n"
      "  \"info\": {\n"
      "    \"note\": \"two\\nlines\\\\\",\n"
      "    \"solver\": \"mps\"\n"
      "  }\n"
      "}\n";
  EXPECT_EQ(to_json(example()), expected);
  RunSummary empty;
  EXPECT_NE(to_json(empty).find("\"statistics\": {},\n  \"info\": {}\n}"), std::string::npos) << to_json(empty);
}

TEST(RunSummary, WrittenAtomically) {
  test::ScratchDir dir;
  write_run_summary(dir / "summary.json", example());
  EXPECT_EQ(test::read_all(dir / "summary.json"), to_json(example()));
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"summary.json"});
  EXPECT_THROW(write_run_summary(dir / "missing" / "summary.json", example()), Error);
}

}  // namespace
}  // namespace ryushi::io
