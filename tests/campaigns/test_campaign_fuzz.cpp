// 200 mutated variants of the example campaigns never crash the reader: each either reads into a
// valid plan or gives one InputError naming the file. Mutations are drawn from a fixed seed so a
// failure reproduces; the variant that failed is printed.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "campaign_test_support.hpp"
#include "campaigns/campaign_file.hpp"
#include "campaigns/case_expansion.hpp"
#include "core/error.hpp"

namespace vft::campaigns {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// One mutation of a kind chosen at random: the kinds a user's edits (or a broken file) produce.
std::string mutate(const std::string& text, std::mt19937& rng) {
  auto lines = split_lines(text);
  // An earlier truncation can leave nothing to edit; an empty file stays empty (and is an error).
  if (lines.empty()) return text;
  auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  const std::vector<std::string> values{"-1",
                                        "0",
                                        "1e308",
                                        "-1e308",
                                        "nan",
                                        "inf",
                                        "\"\"",
                                        "\"x\"",
                                        "[]",
                                        "{}",
                                        "true",
                                        "[1, \"a\"]",
                                        "{ start = 1, stop = 0, step = 1 }",
                                        "{ start = 0, stop = 1e9, step = 1e-9 }",
                                        "99999999999"};
  const std::size_t kind = pick(8);
  const std::size_t i = pick(lines.size());
  switch (kind) {
    case 0:  // drop a line
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    case 1:  // duplicate a line
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
      break;
    case 2: {  // replace a value
      const auto eq = lines[i].find(" = ");
      if (eq != std::string::npos)
        lines[i] = lines[i].substr(0, eq + 3) + values[pick(values.size())];
      break;
    }
    case 3:  // a misspelt key
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), "colour = \"red\"");
      break;
    case 4: {  // a character changed
      if (!lines[i].empty()) {
        const std::string chars = "=[]{}\"'#.,x0 \\";
        lines[i][pick(lines[i].size())] = chars[pick(chars.size())];
      }
      break;
    }
    case 5:  // truncated file
      return text.substr(0, pick(text.size()));
    case 6:  // two lines swapped (a key moves to another table)
      std::swap(lines[i], lines[pick(lines.size())]);
      break;
    default:  // a table header duplicated or removed
      for (auto& l : lines) {
        if (!l.empty() && l[0] == '[' && pick(3) == 0) {
          l = pick(2) == 0 ? "" : l;
          if (!l.empty()) lines.push_back(l);
          break;
        }
      }
      break;
  }
  return join_lines(lines);
}

TEST(CampaignFuzz, TwoHundredMutantsGiveAPlanOrOneInputError) {
  const auto dir = testing::example_campaigns();
  const std::vector<std::string> examples{"static_sweep.toml", "slurm_dynamic.toml",
                                          "demo_small.toml"};
  std::mt19937 rng(20261213);
  int plans = 0, errors = 0;
  for (int n = 0; n < 200; ++n) {
    const std::string& name = examples[static_cast<std::size_t>(n) % examples.size()];
    std::string text = read_text(dir / name);
    const int edits = 1 + n % 3;  // one to three mutations on top of each other
    for (int k = 0; k < edits; ++k) text = mutate(text, rng);
    try {
      const CampaignSpec spec = read_campaign_string(text, name, dir);
      const CampaignPlan plan = expand_campaign(spec);
      EXPECT_FALSE(plan.cases.empty());
      EXPECT_FALSE(plan.tasks.empty());
      ++plans;
    } catch (const InputError& e) {
      // The error names the file it is about (the campaign or the aircraft it points to).
      EXPECT_FALSE(e.where().file.empty()) << "variant " << n << ":\n" << text;
      EXPECT_FALSE(e.problem().empty());
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "variant " << n << " threw something other than InputError: " << e.what()
                    << "\n"
                    << text;
    }
  }
  // Both outcomes occur: the mutations neither all break the file nor all miss.
  EXPECT_GT(plans, 10);
  EXPECT_GT(errors, 50);
  std::cout << "200 variants: " << plans << " valid plans, " << errors << " input errors\n";
}

}  // namespace
}  // namespace vft::campaigns
