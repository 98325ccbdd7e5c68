// [[matrix]] blocks of experiment files: one block stands for the product of its lists, each
// combination an [[arm]] (docs/experiments.md, "Arm matrices"). [[teacher_matrix]] blocks do
// the same for [[teacher]] tables, so that a sweep can train one learned teacher per budget
// or student. The expansion happens on the
// parsed TOML tree, before scales and overrides, so an expanded file is, from then on, the
// hand-written file it abbreviates: the same arms in the same order, hence the same resolved
// config, config hash, plan and store.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <utility>
#include <vector>

namespace ltt {

// Where an [[arm]] table of the expanded tree came from, for error messages: expanded values
// are new nodes without source positions, so their matrix lines are kept here.
struct ArmSource {
  std::string prefix;  // "arm[2]." (the third hand-written arm) or "matrix[0]."
  std::string arm;     // the expanded arm's name ("" for a hand-written arm)
  int line = 0;        // the [[matrix]] header's line (0 for a hand-written arm)
  std::vector<std::pair<const toml::node*, int>> value_lines;  // expanded value -> its line
  std::string noun = "arm";  // what the block made: "arm" or "teacher"

  int LineOf(const toml::node* node) const;  // 0 when `node` was not made by the expansion
};

// What a kind of block makes: [[matrix]] blocks make [[arm]] tables, [[teacher_matrix]]
// blocks [[teacher]] tables. `noun` names one made table in error messages.
struct MatrixKind {
  std::string block;   // "matrix"
  std::string target;  // "arm"
  std::string noun;    // "arm"
};
const MatrixKind& ArmMatrixKind();
const MatrixKind& TeacherMatrixKind();

// Replaces every `kind.block` table of `root` by the `kind.target` tables it expands to, as
// ExpandArmMatrices does for arms; `keys` are the keys of a target table.
std::vector<ArmSource> ExpandMatrices(toml::table& root, const std::string& path,
                                      const MatrixKind& kind, const std::vector<std::string>& keys,
                                      long max_tables);

// Replaces every [[matrix]] table of `root` by the [[arm]] tables it expands to, placed among
// the hand-written [[arm]] tables in file order (a block's arms where the block is written),
// and returns one ArmSource per table of the resulting [[arm]] array. `arm_keys` are the keys
// of an [[arm]] table; any other key of a block is a variable that patterns name. Throws
// ltt::Error "path:line: matrix[i].key: what" for a malformed block. A tree without
// [[matrix]] is left as it is.
std::vector<ArmSource> ExpandArmMatrices(toml::table& root, const std::string& path,
                                         const std::vector<std::string>& arm_keys, long max_arms);

}  // namespace ltt
