#include "ltt/run/arm_matrix.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "ltt/core/error.h"

namespace ltt {
namespace {

// A key's value in one combination: the node of the block it came from, and its line.
struct Bound {
  std::string key;
  const toml::node* value;
  int line;
};
using Combination = std::vector<Bound>;

int LineOf(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

// A table's keys in the order they are written: toml++ keeps them sorted, and the order of a
// block's lists is the order of its arms.
std::vector<std::pair<std::string, const toml::node*>> InFileOrder(const toml::table& t) {
  std::vector<std::pair<std::string, const toml::node*>> keys;
  for (auto&& [k, v] : t) keys.emplace_back(std::string(k.str()), &v);
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
    const auto& x = a.second->source().begin;
    const auto& y = b.second->source().begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });
  return keys;
}

// A pattern's pieces: literal text, or the key a "{key}" names ("{{" and "}}" are braces).
struct Piece {
  bool is_key;
  std::string text;
};

bool KeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// The pieces of `s`, or the reason it is no pattern.
std::vector<Piece> ParsePattern(std::string_view s, std::string& error) {
  std::vector<Piece> pieces;
  std::string literal;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if ((c == '{' || c == '}') && i + 1 < s.size() && s[i + 1] == c) {
      literal += c;
      ++i;
      continue;
    }
    if (c == '}') {
      error = "a '}' without '{' (write }} for a brace)";
      return {};
    }
    if (c != '{') {
      literal += c;
      continue;
    }
    const std::size_t close = s.find('}', i + 1);
    const std::string_view key =
        close == std::string_view::npos ? std::string_view() : s.substr(i + 1, close - i - 1);
    if (close == std::string_view::npos || key.empty() ||
        !std::all_of(key.begin(), key.end(), KeyChar)) {
      error = "a '{' that starts no {key} (write {{ for a brace)";
      return {};
    }
    if (!literal.empty()) pieces.push_back({false, literal});
    literal.clear();
    pieces.push_back({true, std::string(key)});
    i = close;
  }
  if (!literal.empty()) pieces.push_back({false, literal});
  return pieces;
}

// "an arm", "a teacher"
std::string Article(const std::string& noun) {
  return noun.empty() || std::string("aeiou").find(noun[0]) == std::string::npos ? "a" : "an";
}

// A value as a pattern shows it: the TOML text of a number or a boolean.
std::string ValueText(const toml::node& n) {
  if (const auto s = n.value<std::string>(); s && n.is_string()) return *s;
  std::ostringstream out;
  n.visit([&](auto&& v) {
    if constexpr (toml::is_value<decltype(v)>) out << v;
  });
  return out.str();
}

class BlockExpander {
 public:
  BlockExpander(const std::string& path, const toml::table& block, int index,
                const MatrixKind& kind, const std::set<std::string>& arm_keys)
      : path_(path),
        block_(block),
        prefix_(kind.block + "[" + std::to_string(index) + "]."),
        noun_(kind.noun),
        arm_keys_(arm_keys) {}

  [[noreturn]] void Fail(int line, const std::string& key, const std::string& what) const {
    throw Error(path_ + ":" + (line > 0 ? std::to_string(line) : "(override)") + ": " + prefix_ +
                key + ": " + what);
  }

  // The block's shape, its patterns and its keys, before anything is expanded.
  void Check(long max_arms) {
    CheckTable(block_, true);
    for (const auto& [line, key, pattern, named] : patterns_)
      if (!set_.count(named))
        Fail(line, key,
             "'" + Shorten(pattern) + "' names " + named + ", which the block does not set");
    for (const auto& [key, line] : keys_)
      if (!arm_keys_.count(key) && !named_.count(key)) {
        std::string list;
        for (const auto& k : arm_keys_) list += (list.empty() ? "" : ", ") + k;
        Fail(line, key,
             "unknown key (expected " + Article(noun_) + " " + noun_ + " key: " + list +
                 "; or a variable that a {pattern} of the block names)");
      }
    if (!set_.count("name"))
      Fail(LineOf(block_), "name",
           "missing (required): the " + noun_ + "s' name pattern, e.g. \"{student}-{teacher}\"");
    if (Count(block_, max_arms + 1) > max_arms)
      Fail(LineOf(block_), "name",
           "more than " + std::to_string(max_arms) + " combinations: split the sweep");
  }

  // The arms, in the block's order: the first list varies slowest.
  std::vector<ArmSource> Expand(std::vector<toml::table>& arms) {
    std::vector<Combination> combinations = Options(block_, true);
    const toml::array* exclude = block_["exclude"].as_array();
    std::vector<int> excluded_by(exclude ? exclude->size() : 0, 0);
    std::vector<ArmSource> sources;
    std::map<std::string, int> made;
    for (const Combination& combination : combinations) {
      std::map<std::string, const Bound*> bound;
      for (const Bound& b : combination)
        if (!bound.emplace(b.key, &b).second)
          Fail(b.line, b.key,
               "set twice for one " + noun_ + " (also on line " +
                   std::to_string(bound[b.key]->line) + ")");
      std::map<std::string, std::string> text;
      auto resolve = [&](const std::string& key) { return Resolve(key, bound, text, {}); };
      bool skip = false;
      for (std::size_t e = 0; exclude && e < exclude->size(); ++e) {
        bool all = true;
        for (auto&& [k, v] : *(*exclude)[e].as_table()) {
          const std::string key(k.str());
          all = all && bound.count(key) && resolve(key) == ValueText(v);
        }
        if (all) {
          ++excluded_by[e];
          skip = true;
        }
      }
      if (skip) continue;
      toml::table arm;
      ArmSource source;
      source.prefix = prefix_;
      source.line = LineOf(block_);
      source.arm = resolve("name");
      source.noun = noun_;
      if (!made.emplace(source.arm, 0).second)
        Fail(bound["name"]->line, "name",
             "'" + Shorten(source.arm) + "' is made twice by this block");
      for (const auto& [bound_key, b] : bound) {
        // a named copy: lambdas may not capture structured bindings before clang 16 (the
        // fuzzers' compiler is clang 14)
        const auto& key = bound_key;
        if (!arm_keys_.count(key)) continue;
        if (b->value->is_string())
          arm.insert(key, resolve(key));
        else
          b->value->visit([&](auto&& v) {
            if constexpr (toml::is_value<decltype(v)>) arm.insert(key, v);
          });
        source.value_lines.emplace_back(arm.get(key), b->line);
      }
      arms.push_back(std::move(arm));
      sources.push_back(std::move(source));
    }
    for (std::size_t e = 0; e < excluded_by.size(); ++e)
      if (excluded_by[e] == 0)
        Fail(LineOf((*exclude)[e]), "exclude", "matches no " + noun_ + " of the block");
    if (sources.empty())
      Fail(LineOf(block_), "exclude", "excludes every " + noun_ + " of the block");
    return sources;
  }

 private:
  struct Pattern {
    int line;
    std::string key, pattern, named;
  };

  // Every value of `t` (the block, or an element of a list of tables): a value, a non-empty
  // list of values, or a non-empty list of tables (alternatives, each a sub-matrix).
  void CheckTable(const toml::table& t, bool top) {
    for (const auto& [key, node] : InFileOrder(t)) {
      if (key == "exclude") {
        if (!top) Fail(LineOf(*node), key, "only the block itself may exclude " + noun_ + "s");
        continue;  // checked once everything else is known
      }
      const toml::array* list = node->as_array();
      if (list && list->empty())
        Fail(LineOf(*node), key, "an empty list (it would make no " + noun_ + "s)");
      // a list of tables is a list of alternatives: its key only names it, it sets nothing
      const bool tables = list && (*list)[0].is_table();
      if (!tables) {
        keys_.emplace_back(key, LineOf(*node));
        set_.insert(key);
      }
      if (list) {
        for (const toml::node& e : *list) {
          if (e.is_table() != tables || e.is_array())
            Fail(LineOf(e), key, "expected a list of values or a list of tables, not a mix");
          if (tables)
            CheckTable(*e.as_table(), false);
          else
            CheckValue(key, e);
        }
      } else if (node->is_table()) {
        Fail(LineOf(*node), key, "expected a value or a list (of values or of tables)");
      } else {
        CheckValue(key, *node);
      }
    }
    if (top) CheckExclude();
  }

  void CheckValue(const std::string& key, const toml::node& v) {
    if (!v.is_string()) return;
    std::string error;
    const std::string s = *v.value<std::string>();
    const std::vector<Piece> pieces = ParsePattern(s, error);
    if (!error.empty()) Fail(LineOf(v), key, "'" + Shorten(s) + "': " + error);
    for (const Piece& p : pieces)
      if (p.is_key) {
        if (p.text == key) Fail(LineOf(v), key, "'" + Shorten(s) + "' names its own key");
        named_.insert(p.text);
        patterns_.push_back({LineOf(v), key, s, p.text});
      }
  }

  void CheckExclude() {
    const toml::node* n = block_.get("exclude");
    if (!n) return;
    const toml::array* list = n->as_array();
    if (!list || list->empty())
      Fail(LineOf(*n), "exclude", "expected a list of tables such as { teacher = \"none\" }");
    for (const toml::node& e : *list) {
      const toml::table* t = e.as_table();
      if (!t || t->empty())
        Fail(LineOf(e), "exclude", "expected a list of tables such as { teacher = \"none\" }");
      for (auto&& [k, v] : *t) {
        const std::string key(k.str());
        if (!set_.count(key)) Fail(LineOf(v), "exclude", key + ": not a key of the block");
        if (!v.is_value()) Fail(LineOf(v), "exclude", key + ": expected a value");
      }
    }
  }

  // How many combinations `t` makes, at most `cap`.
  static long Count(const toml::table& t, long cap) {
    long n = 1;
    for (auto&& [k, v] : t) {
      if (k.str() == "exclude") continue;
      long f = 1;
      if (const toml::array* list = v.as_array()) {
        if (!list->empty() && (*list)[0].is_table()) {
          f = 0;
          for (const toml::node& e : *list) f = std::min(cap, f + Count(*e.as_table(), cap));
        } else {
          f = static_cast<long>(list->size());
        }
      }
      n = (f > 0 && n > cap / f) ? cap : std::min(cap, n * f);
    }
    return n;
  }

  // The combinations of `t`: the product of its keys' options, the first key outermost.
  std::vector<Combination> Options(const toml::table& t, bool top) const {
    std::vector<Combination> result(1);
    for (const auto& [key, node] : InFileOrder(t)) {
      if (top && key == "exclude") continue;
      std::vector<Combination> options;
      if (const toml::array* list = node->as_array()) {
        for (const toml::node& e : *list) {
          if (const toml::table* element = e.as_table()) {
            for (Combination& c : Options(*element, false)) options.push_back(std::move(c));
          } else {
            options.push_back({{key, &e, LineOf(e)}});
          }
        }
      } else {
        options.push_back({{key, node, LineOf(*node)}});
      }
      std::vector<Combination> product;
      product.reserve(result.size() * options.size());
      for (const Combination& a : result)
        for (const Combination& b : options) {
          Combination c = a;
          c.insert(c.end(), b.begin(), b.end());
          product.push_back(std::move(c));
        }
      result = std::move(product);
    }
    return result;
  }

  // The text of `key` in one combination, its {patterns} filled in.
  std::string Resolve(const std::string& key, std::map<std::string, const Bound*>& bound,
                      std::map<std::string, std::string>& text,
                      std::vector<std::string> visiting) const {
    if (const auto it = text.find(key); it != text.end()) return it->second;
    const Bound& b = *bound.at(key);
    if (!b.value->is_string()) return text[key] = ValueText(*b.value);
    visiting.push_back(key);
    std::string error, out;
    const std::string pattern = *b.value->value<std::string>();
    for (const Piece& p : ParsePattern(pattern, error)) {
      if (!p.is_key) {
        out += p.text;
        continue;
      }
      if (std::find(visiting.begin(), visiting.end(), p.text) != visiting.end())
        Fail(b.line, key,
             "'" + Shorten(pattern) + "' names " + p.text + ", whose pattern names " + key +
                 " again");
      if (!bound.count(p.text))
        Fail(b.line, key,
             "'" + Shorten(pattern) + "' names " + p.text +
                 ", which is not set for every arm (only some alternatives set it)");
      out += Resolve(p.text, bound, text, visiting);
    }
    return text[key] = out;
  }

  const std::string& path_;
  const toml::table& block_;
  std::string prefix_;
  std::string noun_;
  const std::set<std::string>& arm_keys_;
  std::vector<std::pair<std::string, int>> keys_;  // every key of the block and its elements
  std::set<std::string> set_;                      // the keys set somewhere in the block
  std::set<std::string> named_;                    // the keys some pattern names
  std::vector<Pattern> patterns_;
};

[[noreturn]] void Fail(const std::string& path, const toml::node& n, const std::string& key,
                       const std::string& what) {
  throw Error(path + ":" + std::to_string(LineOf(n)) + ": " + key + ": " + what);
}

}  // namespace

int ArmSource::LineOf(const toml::node* node) const {
  for (const auto& [made, at] : value_lines)
    if (made == node) return at;
  return 0;
}

const MatrixKind& ArmMatrixKind() {
  static const MatrixKind kind{"matrix", "arm", "arm"};
  return kind;
}

const MatrixKind& TeacherMatrixKind() {
  static const MatrixKind kind{"teacher_matrix", "teacher", "teacher"};
  return kind;
}

std::vector<ArmSource> ExpandArmMatrices(toml::table& root, const std::string& path,
                                         const std::vector<std::string>& arm_keys, long max_arms) {
  return ExpandMatrices(root, path, ArmMatrixKind(), arm_keys, max_arms);
}

std::vector<ArmSource> ExpandMatrices(toml::table& root, const std::string& path,
                                      const MatrixKind& kind, const std::vector<std::string>& keys,
                                      long max_tables) {
  toml::node* matrix = root.get(kind.block);
  if (!matrix) return {};
  toml::array* blocks = matrix->as_array();
  if (!blocks) Fail(path, *matrix, kind.block, "expected [[" + kind.block + "]] tables");
  for (const toml::node& b : *blocks)
    if (!b.is_table()) Fail(path, b, kind.block, "expected a table");
  toml::array empty;
  toml::array* hand = &empty;
  if (toml::node* target = root.get(kind.target)) {
    hand = target->as_array();
    if (!hand) Fail(path, *target, kind.target, "expected [[" + kind.target + "]] tables");
    for (const toml::node& a : *hand)
      if (!a.is_table()) Fail(path, a, kind.target, "expected a table");
  }
  // every block is checked whole before any table is made: the first error is the first problem
  const std::set<std::string> key_set(keys.begin(), keys.end());
  for (std::size_t i = 0; i < blocks->size(); ++i)
    BlockExpander(path, *(*blocks)[i].as_table(), static_cast<int>(i), kind, key_set)
        .Check(max_tables);
  // hand-written tables and blocks in file order
  struct Entry {
    int line;
    bool is_block;
    std::size_t index;
  };
  std::vector<Entry> order;
  for (std::size_t i = 0; i < hand->size(); ++i) order.push_back({LineOf((*hand)[i]), false, i});
  for (std::size_t i = 0; i < blocks->size(); ++i) order.push_back({LineOf((*blocks)[i]), true, i});
  std::stable_sort(order.begin(), order.end(),
                   [](const Entry& a, const Entry& b) { return a.line < b.line; });
  std::vector<toml::table> tables;
  std::vector<ArmSource> sources;
  for (const Entry& e : order) {
    if (e.is_block) {
      BlockExpander block(path, *(*blocks)[e.index].as_table(), static_cast<int>(e.index), kind,
                          key_set);
      for (ArmSource& s : block.Expand(tables)) sources.push_back(std::move(s));
    } else {
      // moved, not copied: a moved node keeps its source position for later errors
      tables.push_back(std::move(*(*hand)[e.index].as_table()));
      sources.push_back({kind.target + "[" + std::to_string(e.index) + "].", "", 0, {}});
    }
  }
  toml::array made;
  for (toml::table& t : tables) made.push_back(std::move(t));
  root.insert_or_assign(kind.target, std::move(made));
  root.erase(kind.block);
  return sources;
}

}  // namespace ltt
