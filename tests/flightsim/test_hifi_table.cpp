// The gridded tables behind the NASA TP-1538 F-16 model: cell search, multilinear
// interpolation, and the reader's errors (file, line, column, expected count).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "flightsim/aero/hifi_table.hpp"
#include "tests/flightsim/test_hifi_support.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

namespace fs = std::filesystem;
using hifi_test::ScratchDir;

// Sums of a few products of O(1) numbers: round-off only.
constexpr testing::Tolerance kHifiTableRoundOff{1e-13, 1e-14};

InputError read_error(const fs::path& file, std::size_t expected) {
  try {
    read_hifi_numbers(file, expected, "T on A x B = 2 x 2");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << file;
  return InputError({}, "none");
}

TEST(HifiAxis, LocatesNodesAndCellsOnANonUniformAxis) {
  const HifiAxis axis("A", {-20, -10, 0, 5, 30});
  EXPECT_EQ(axis.locate(-20).index, 0u);
  EXPECT_EQ(axis.locate(-20).fraction, 0.0);
  EXPECT_EQ(axis.locate(0).index, 2u);
  EXPECT_EQ(axis.locate(0).fraction, 0.0);
  EXPECT_EQ(axis.locate(2.5).index, 2u);
  EXPECT_EQ(axis.locate(2.5).fraction, 0.5);
  EXPECT_EQ(axis.locate(20).index, 3u);
  EXPECT_CLOSE(axis.locate(20).fraction, 0.6, kHifiTableRoundOff);
  EXPECT_EQ(axis.locate(30).index, 3u);  // the last node ends the last cell
  EXPECT_EQ(axis.locate(30).fraction, 1.0);
}

TEST(HifiAxis, ClampsOutsideTheAxisAndMapsNanToTheFirstNode) {
  const HifiAxis axis("A", {-20, -10, 0, 5, 30});
  EXPECT_EQ(axis.locate(-1e9).index, 0u);
  EXPECT_EQ(axis.locate(-1e9).fraction, 0.0);
  EXPECT_EQ(axis.locate(31).index, 3u);
  EXPECT_EQ(axis.locate(31).fraction, 1.0);
  const auto nan = axis.locate(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(nan.index, 0u);  // a valid cell, never an out-of-range index
  EXPECT_EQ(nan.fraction, 0.0);
}

TEST(HifiAxis, RejectsNodesThatDoNotIncrease) {
  EXPECT_THROW(HifiAxis("A", {0, 1, 1, 2}), std::invalid_argument);
  EXPECT_THROW(HifiAxis("A", {0}), std::invalid_argument);
}

TEST(HifiTable, ReproducesNodesExactlyAndMultilinearFunctionsEverywhere) {
  const HifiAxis x("X", {-20, -5, 0, 10, 45});
  const HifiAxis y("Y", {-30, -2, 0, 2, 30});
  const HifiAxis z("Z", {-25, -10, 0, 10, 25});
  // f = 1 + 0.1 x - 0.2 y + 0.03 z + 0.004 x y z is multilinear: interpolation is exact for it.
  const auto f = [](double a, double b, double c) {
    return 1 + 0.1 * a - 0.2 * b + 0.03 * c + 0.004 * a * b * c;
  };
  std::vector<double> values;
  for (double c : z.nodes())
    for (double b : y.nodes())
      for (double a : x.nodes()) values.push_back(f(a, b, c));
  const HifiTable table("F", {5, 5, 5}, values);
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t j = 0; j < 5; ++j)
      for (std::size_t i = 0; i < 5; ++i) {
        const double at =
            table.at(x.locate(x.nodes()[i]), y.locate(y.nodes()[j]), z.locate(z.nodes()[k]));
        EXPECT_EQ(at, values[i + 5 * (j + 5 * k)]) << i << " " << j << " " << k;
      }
  for (const auto& p :
       {std::array{-12.5, 1.0, 3.0}, std::array{44.0, -29.0, -24.0}, std::array{0.3, 0.7, 17.0}}) {
    EXPECT_CLOSE(table.at(x.locate(p[0]), y.locate(p[1]), z.locate(p[2])), f(p[0], p[1], p[2]),
                 kHifiTableRoundOff);
  }
}

TEST(HifiTable, CellCentreIsTheMeanOfItsCorners) {
  const HifiAxis x("X", {0, 1, 3});
  const HifiAxis y("Y", {0, 4});
  const std::vector<double> v{0.3, -1.7, 2.9, 5.0, 0.11, -0.4};  // x fastest
  const HifiTable table("T", {3, 2}, v);
  EXPECT_CLOSE(table.at(x.locate(2.0), y.locate(2.0)), (-1.7 + 2.9 + 0.11 - 0.4) / 4,
               kHifiTableRoundOff);
  const HifiTable line("L", {3}, {0.3, -1.7, 2.9});
  EXPECT_CLOSE(line.at(x.locate(0.5)), (0.3 - 1.7) / 2, kHifiTableRoundOff);
  EXPECT_THROW(HifiTable("T", {3, 2}, {1.0, 2.0}), std::invalid_argument);
}

TEST(HifiTable, TheShippedCxTableReproducesItsFileAtEveryNode) {
  const fs::path dir = hifi_test::shipped_dir();
  const auto alpha = read_hifi_axis(dir / "ALPHA1.dat", "ALPHA1", 20);
  const auto beta = read_hifi_axis(dir / "BETA1.dat", "BETA1", 19);
  const auto dh = read_hifi_axis(dir / "DH1.dat", "DH1", 5);
  const auto cx =
      read_hifi_table(dir / "CX0120_ALPHA1_BETA1_DH1_201.dat", "Cx", {&alpha, &beta, &dh});
  // An independent parse of the file (iostream), alpha fastest, then beta, then dh.
  const auto raw = hifi_test::read_all(dir / "CX0120_ALPHA1_BETA1_DH1_201.dat");
  ASSERT_EQ(raw.size(), 1900u);
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t j = 0; j < 19; ++j)
      for (std::size_t i = 0; i < 20; ++i) {
        EXPECT_EQ(cx.at(alpha.locate(alpha.nodes()[i]), beta.locate(beta.nodes()[j]),
                        dh.locate(dh.nodes()[k])),
                  raw[i + 20 * (j + 19 * k)]);
      }
}

TEST(HifiReader, ReadsSignedNumbersAcrossLines) {
  const ScratchDir dir;
  const auto values =
      read_hifi_numbers(dir.write("ok.dat", " +5.0 -1e-3\n\t.25  \r\n+0\n"), 4, "T");
  EXPECT_EQ(values, (std::vector<double>{5.0, -1e-3, 0.25, 0.0}));
}

TEST(HifiReader, MissingFileNamesTheFileAndWhatWasExpected) {
  const auto e = read_error(fs::temp_directory_path() / "vft_no_such_table.dat", 4);
  EXPECT_NE(e.where().file.find("vft_no_such_table.dat"), std::string::npos);
  EXPECT_NE(e.problem().find("cannot open"), std::string::npos);
  EXPECT_NE(e.problem().find("4 numbers (T on A x B = 2 x 2)"), std::string::npos) << e.what();
}

TEST(HifiReader, BadTokenGivesLineAndColumn) {
  const ScratchDir dir;
  const auto e = read_error(dir.write("bad.dat", "1 2\n3  0.5x\n"), 4);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 4);
  EXPECT_NE(e.problem().find("expected a finite number (value 4 of 4"), std::string::npos)
      << e.what();
  EXPECT_NE(e.problem().find("'0.5x'"), std::string::npos);
  EXPECT_EQ(read_error(dir.write("nan.dat", "1 nan 2 3"), 4).where().column, 3);
  EXPECT_EQ(read_error(dir.write("inf.dat", "1 2 3 -inf"), 4).where().column, 7);
}

TEST(HifiReader, CountMismatchSaysExpectedAndFound) {
  const ScratchDir dir;
  const auto few = read_error(dir.write("few.dat", "1 2\n3\n\n"), 4);
  EXPECT_EQ(few.where().line, 2);  // the last line with a number
  EXPECT_NE(few.problem().find("expected 4 numbers (T on A x B = 2 x 2), found 3"),
            std::string::npos)
      << few.what();
  const auto many = read_error(dir.write("many.dat", "1 2\n3 4\n 5 6\n"), 4);
  EXPECT_EQ(many.where().line, 3);  // the first extra number
  EXPECT_EQ(many.where().column, 2);
  EXPECT_NE(many.problem().find("expected 4 numbers (T on A x B = 2 x 2), found 6"),
            std::string::npos)
      << many.what();
  const auto empty = read_error(dir.write("empty.dat", ""), 4);
  EXPECT_EQ(empty.where().line, 1);
  EXPECT_NE(empty.problem().find("found 0"), std::string::npos);
}

TEST(HifiReader, BreakpointsMustIncrease) {
  const ScratchDir dir;
  try {
    read_hifi_axis(dir.write("axis.dat", "-30 -25 -25 0"), "BETA1", 4);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("BETA1 breakpoints must increase strictly"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vft::flightsim
