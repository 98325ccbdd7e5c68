// Both feature sets against the reference recordings, every state and every legal move,
// with exact equality; and the teacher Q-values of teacher-policies/customQ.txt, both from
// that file and from the project's copy of it (data/policies/paper-acting-custom-q.policy).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "ltt/domains/pacman/engine/state_string.h"
#include "ltt/domains/pacman/features/custom_features.h"
#include "ltt/domains/pacman/features/depth_features.h"
#include "ltt/domains/pacman/pacman_domain.h"
#include "ltt/learn/linear_q.h"
#include "ltt/learn/policy_file.h"
#include "reference.h"

namespace ltt {
namespace {

struct MoveRow {
  Move move;
  std::vector<double> depth, custom;
  double teacher_q;
};

struct StateCase {
  std::string state;
  std::vector<MoveRow> rows;
};

std::vector<double> Numbers(const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(std::strtod(w.c_str(), nullptr));
  return out;
}

// "<ACTION> <16 depth> | <7 custom> | <q>" with optional surrounding table pipes
MoveRow ParseRow(const std::string& text) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string p; std::getline(in, p, '|');) parts.push_back(p);
  MoveRow row;
  std::istringstream first(parts[0]);
  std::string move;
  first >> move;
  row.move = *ParseMove(move);
  std::string rest;
  std::getline(first, rest);
  row.depth = Numbers(rest);
  row.custom = Numbers(parts[1]);
  row.teacher_q = std::strtod(parts[2].c_str(), nullptr);
  return row;
}

std::vector<StateCase> ReadFull() {
  std::ifstream in(testing::ReferenceFile("feature-vectors-full.txt"));
  std::vector<StateCase> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("STATE ", 0) == 0)
      cases.push_back({line.substr(6), {}});
    else if (line.rfind("F ", 0) == 0)
      cases.back().rows.push_back(ParseRow(line.substr(2)));
  }
  return cases;
}

std::vector<StateCase> ReadCommented() {
  std::ifstream in(testing::ReferenceFile("feature-vectors.md"));
  std::vector<StateCase> cases;
  bool in_code = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      in_code = !in_code;
      continue;
    }
    if (in_code && line.find(',') != std::string::npos) {
      cases.push_back({line, {}});
      continue;
    }
    if (line.rfind("| ", 0) == 0 && !cases.empty()) {
      const std::string body = line.substr(2);
      std::istringstream w(body);
      std::string first;
      w >> first;
      if (!ParseMove(first)) continue;  // header or separator row
      // "| RIGHT | depth | custom | q |" -> "RIGHT depth | custom | q"
      std::string row = body;
      row.replace(row.find('|'), 1, " ");
      cases.back().rows.push_back(ParseRow(row));
    }
  }
  return cases;
}

void CheckCases(const std::vector<StateCase>& cases) {
  const auto maze = Maze::A();
  DepthFeatures depth(maze);
  CustomFeatures custom(maze);
  const Policy teacher =
      ReadPolicy(testing::ReferenceFile("teacher-policies/customQ.txt"), "custom",
                 [](const std::string&) { return std::make_shared<PacmanDomain>(); });
  LinearQ teacher_q(7);
  teacher_q.SetWeights(teacher.bias, teacher.weights);
  // the project's shipped copy of that teacher, the paper's acting policy, in its own format
  const Policy shipped =
      ReadPolicy(std::string(LTT_SOURCE_DIR) + "/data/policies/paper-acting-custom-q.policy");
  ASSERT_FALSE(shipped.plain_format);
  ASSERT_EQ(shipped.features, "custom");
  LinearQ shipped_q(7);
  shipped_q.SetWeights(shipped.bias, shipped.weights);
  int pairs = 0;
  for (const StateCase& c : cases) {
    const GameState s = ParseState(*maze, c.state);
    const MoveList& legal = maze->legal(s.pacman_node);
    ASSERT_EQ(legal.size(), static_cast<int>(c.rows.size())) << c.state;
    std::vector<double> all(static_cast<std::size_t>(legal.size()) * 7);
    custom.ExtractAll(s, legal, all);
    for (int i = 0; i < legal.size(); ++i) {
      const MoveRow& row = c.rows[static_cast<std::size_t>(i)];
      ASSERT_EQ(legal[i], row.move) << c.state;
      std::vector<double> d(16), cu(7);
      depth.Extract(s, row.move, d);
      custom.Extract(s, row.move, cu);
      EXPECT_EQ(d, row.depth) << "depth, move " << MoveName(row.move) << ", state " << c.state;
      EXPECT_EQ(cu, row.custom) << "custom, move " << MoveName(row.move) << ", state " << c.state;
      const std::vector<double> from_all(all.begin() + i * 7, all.begin() + (i + 1) * 7);
      EXPECT_EQ(from_all, cu) << "ExtractAll differs from Extract";
      EXPECT_EQ(teacher_q.Value(cu), row.teacher_q) << "teacher Q, state " << c.state;
      EXPECT_EQ(shipped_q.Value(cu), row.teacher_q) << "shipped paper policy, state " << c.state;
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 0);
}

TEST(FeatureReferenceTest, EveryStateOfTheFullFile) {
  const auto cases = ReadFull();
  ASSERT_GT(cases.size(), 250u);
  CheckCases(cases);
}

TEST(FeatureReferenceTest, EveryCommentedState) {
  const auto cases = ReadCommented();
  ASSERT_EQ(cases.size(), 9u);
  CheckCases(cases);
}

}  // namespace
}  // namespace ltt
