// The checked TOML reader: typed access, bounds, positions in errors, unknown keys.
#include <gtest/gtest.h>

#include "core/toml_reader.hpp"

namespace vft {
namespace {

TomlDocument parse_toml_text(const char* text) {
  return TomlDocument::parse_string(text, "test.toml");
}

// Runs f, expects an InputError, returns its one-line message.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(TomlReader, ReadsTypedValues) {
  const auto doc = parse_toml_text(R"(a = 1
b = 2.5
s = "x"
flag = true
v = [1, 2.0, 3]
[t]
k = "v"
[[arr]]
n = 1
[[arr]]
n = 2
)");
  const auto root = doc.root();
  EXPECT_DOUBLE_EQ(root.number("a"), 1.0);  // integers are numbers
  EXPECT_DOUBLE_EQ(root.number("b"), 2.5);
  EXPECT_EQ(root.integer("a"), 1);
  EXPECT_EQ(root.string("s"), "x");
  EXPECT_TRUE(root.boolean("flag"));
  EXPECT_EQ(root.number_array("v", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(root.table("t").string("k"), "v");
  const auto arr = root.table_array("arr");
  ASSERT_EQ(arr.size(), 2u);
  EXPECT_EQ(arr[0].integer("n"), 1);
  EXPECT_EQ(arr[1].integer("n"), 2);
  EXPECT_EQ(arr[1].dotted_path("n"), "arr[1].n");
  EXPECT_NO_THROW(doc.reject_unknown_keys());
}

TEST(TomlReader, DefaultsAndOptionals) {
  const auto root = parse_toml_text("x = 3\n").root();
  EXPECT_DOUBLE_EQ(root.number_or("y", 7.0), 7.0);
  EXPECT_FALSE(root.optional_string("z").has_value());
  EXPECT_FALSE(root.optional_table("t").has_value());
  EXPECT_TRUE(root.table_array("none").empty());
}

TEST(TomlReader, ErrorsNameFileLineAndKey) {
  const auto doc = parse_toml_text("[mass]\nmass_kg = -1\nname = 5\n");
  const auto mass = doc.root().table("mass");
  EXPECT_EQ(error_of([&] { mass.number("mass_kg", NumberBounds::positive()); }),
            "test.toml:2:1: key 'mass.mass_kg': expected a number > 0, got -1");
  EXPECT_EQ(error_of([&] { mass.string("name"); }),
            "test.toml:3:1: key 'mass.name': expected a string, got an integer");
  EXPECT_EQ(error_of([&] { mass.number("missing"); }),
            "test.toml:1:1: key 'mass.missing': missing required key (expected a finite number)");
}

TEST(TomlReader, BoundsAndChoices) {
  const auto root = parse_toml_text("f = 1.5\nk = \"hllc\"\nv = [1, 2]\n").root();
  EXPECT_NE(error_of([&] {
              root.number("f", NumberBounds::closed(0, 1));
            }).find("expected a number in [0, 1], got 1.5"),
            std::string::npos);
  EXPECT_EQ(root.choice("k", {"roe", "hllc"}), "hllc");
  EXPECT_NE(error_of([&] {
              root.choice("k", {"roe", "ausm"});
            }).find("expected one of roe, ausm, got \"hllc\""),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              root.number_array("v", 3);
            }).find("expected an array of 3 numbers, got 2 element(s)"),
            std::string::npos);
}

TEST(TomlReader, UnknownKeyIsReportedWithItsLineAndTheKnownKeys) {
  const auto doc = parse_toml_text("[reference]\narea_m2 = 1\nspam_m = 2\n");
  doc.root().table("reference").number("area_m2");
  EXPECT_EQ(error_of([&] { doc.reject_unknown_keys(); }),
            "test.toml:3:1: key 'reference.spam_m': unknown key (expected one of: area_m2)");
}

TEST(TomlReader, UnreadTableIsOneUnknownKey) {
  const auto doc = parse_toml_text("a = 1\n[extra]\nb = 2\nc = 3\n");
  doc.root().number("a");
  EXPECT_NE(error_of([&] { doc.reject_unknown_keys(); }).find("key 'extra': unknown key"),
            std::string::npos);
}

TEST(TomlReader, SyntaxErrorHasPosition) {
  const std::string msg = error_of([] { parse_toml_text("a = 1\nb = = 2\n"); });
  EXPECT_EQ(msg.rfind("test.toml:2:", 0), 0u) << msg;
  EXPECT_NE(msg.find("TOML syntax error"), std::string::npos);
}

TEST(TomlReader, MissingFile) {
  EXPECT_EQ(error_of([] { TomlDocument::parse_file("/no/such/file.toml"); }),
            "/no/such/file.toml: file not found (expected a TOML file)");
}

TEST(TomlReader, KeysComeInFileOrder) {
  const auto root = parse_toml_text("[s]\nzeta = 1\nalpha = 2\nmid = 3\n").root();
  EXPECT_EQ(root.table("s").keys(), (std::vector<std::string>{"zeta", "alpha", "mid"}));
}

}  // namespace
}  // namespace vft
