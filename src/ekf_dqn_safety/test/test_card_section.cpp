// The tools' blocks in MODEL_CARD.md: written after the trained models' parts, which they
// leave alone (model_card.py keeps the blocks in turn).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "ekf_dqn_safety/card_section.h"

using namespace ekf_dqn_safety;

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(CardSection, BlocksGoAfterBothModelPartsAndReplaceOnlyThemselves) {
  const std::string path = ::testing::TempDir() + "card_section_test.md";
  const std::string models =
      "# Model card: person_near\nnear text\n\n"
      "<!-- person_columns: written by train_locator.py -->\n# Model card: person_columns\n"
      "columns text\n";
  std::ofstream(path) << models;

  writeCardSection(path, "person_eval", "eval 1\n");
  writeCardSection(path, "person_bench", "bench 1\n");
  const std::string marker = std::string(kKeptSectionsMarker) + "\n";
  EXPECT_EQ(readAll(path),
            models + "\n" + marker +
                "\n<!-- begin person_eval -->\neval 1\n<!-- end person_eval -->\n"
                "\n<!-- begin person_bench -->\nbench 1\n<!-- end person_bench -->\n");

  writeCardSection(path, "person_eval", "eval 2\nmore\n");
  EXPECT_EQ(readAll(path),
            models + "\n" + marker +
                "\n<!-- begin person_eval -->\neval 2\nmore\n<!-- end person_eval -->\n"
                "\n<!-- begin person_bench -->\nbench 1\n<!-- end person_bench -->\n");
  std::remove(path.c_str());
}

TEST(CardSection, AMissingCardIsAnError) {
  EXPECT_THROW(writeCardSection(::testing::TempDir() + "no_such_dir/card.md", "x", "y\n"),
               std::runtime_error);
}
