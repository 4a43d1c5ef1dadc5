#pragma once
// A checking YAML reader: reads typed values out of yaml-cpp nodes and collects every problem
// with the file, line, column and key where it was found, so a file's problems are reported all
// at once. The scenario schema (spec.cc) and the sweep block are read through it.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace followsim::yaml {

// "path.key" (just "key" at the top level).
std::string joinKey(const std::string& path, std::string_view key);
// "path[i]".
std::string indexKey(const std::string& path, std::size_t i);
// "a, b, c".
std::string joinList(const std::vector<std::string>& items);
// Levenshtein distance, for "did you mean" hints.
std::size_t editDistance(std::string_view a, std::string_view b);
// What a node is, for "expected X, got Y" messages.
std::string describe(const YAML::Node& n);

// A numeric range check: lo/hi bounds, each inclusive or exclusive.
struct Range {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool lo_open = false, hi_open = false;

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    auto num = [](double v) {
      std::ostringstream s;
      s << v;
      return s.str();
    };
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi)
      return std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
             (hi_open ? ")" : "]");
    if (has_lo) return std::string(lo_open ? "> " : ">= ") + num(lo);
    if (has_hi) return std::string(hi_open ? "< " : "<= ") + num(hi);
    return "any number";
  }
};
inline const Range kAny{};
inline const Range kPositive{0, HUGE_VAL, true, false};
inline const Range kNonNegative{0, HUGE_VAL, false, false};
inline const Range kUnit{0, 1, false, false};

// Collects every problem in the file, each tied to the node where it was found.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  bool ok() const { return problems_.empty(); }
  // The problems in file order (those without a position first).
  std::vector<std::string> problems() const {
    std::vector<Problem> sorted = problems_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
      return std::pair(a.line, a.column) < std::pair(b.line, b.column);
    });
    std::vector<std::string> out;
    for (auto& p : sorted) out.push_back(std::move(p.text));
    return out;
  }

  void report(const YAML::Mark& mark, const std::string& key, const std::string& what) {
    std::string where = file_;
    if (!mark.is_null()) where += ":" + std::to_string(mark.line + 1) + ":" +
                                  std::to_string(mark.column + 1);
    problems_.push_back({mark.is_null() ? -1 : mark.line, mark.is_null() ? -1 : mark.column,
                         where + ": " + (key.empty() ? "" : "key '" + key + "': ") + what});
  }
  void report(const YAML::Node& at, const std::string& key, const std::string& what) {
    report(at.Mark(), key, what);
  }

  // True when n is a map; reports otherwise.
  bool isMap(const YAML::Node& n, const std::string& key) {
    if (n.IsMap()) return true;
    report(n, key, "expected a map, got " + describe(n));
    return false;
  }
  bool isSequence(const YAML::Node& n, const std::string& key) {
    if (n.IsSequence()) return true;
    report(n, key, "expected a list, got " + describe(n));
    return false;
  }

  // Reports keys of `map` that are not in `allowed` (with the allowed list and the closest
  // match) and keys given twice (yaml-cpp silently keeps the first).
  void checkKeys(const YAML::Node& map, const std::string& path,
                 std::initializer_list<std::string_view> allowed) {
    std::vector<std::string> names(allowed.begin(), allowed.end());
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const YAML::Node& k = kv.first;
      if (!k.IsScalar()) {
        report(k, path, "map keys must be plain names, got " + describe(k));
        continue;
      }
      const std::string name = k.Scalar();
      if (!seen.insert(name).second) report(k, joinKey(path, name), "given twice");
      if (std::find(names.begin(), names.end(), name) != names.end()) continue;
      std::string what = "unknown key (allowed: " + joinList(names) + ")";
      const auto best = std::min_element(names.begin(), names.end(), [&](const auto& a,
                                                                        const auto& b) {
        return editDistance(name, a) < editDistance(name, b);
      });
      if (best != names.end() && editDistance(name, *best) <= 2)
        what += "; did you mean '" + *best + "'?";
      report(k, joinKey(path, name), what);
    }
  }

  std::optional<double> number(const YAML::Node& n, const std::string& key,
                               const Range& range = kAny) {
    if (!n.IsScalar() || n.Tag() == "!") {
      report(n, key, "expected a number, got " + (n.IsScalar() ? "the string " : std::string()) +
                         describe(n));
      return std::nullopt;
    }
    double v = 0;
    if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      report(n, key, "expected a number, got " + describe(n));
      return std::nullopt;
    }
    if (!range.contains(v)) {
      report(n, key, "must be " + range.text() + ", got " + n.Scalar());
      return std::nullopt;
    }
    return v;
  }

  std::optional<long long> integer(const YAML::Node& n, const std::string& key,
                                   const Range& range = kAny) {
    long long v = 0;
    if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<long long>::decode(n, v)) {
      report(n, key, "expected an integer, got " + describe(n));
      return std::nullopt;
    }
    if (!range.contains(static_cast<double>(v))) {
      report(n, key, "must be " + range.text() + ", got " + n.Scalar());
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::uint64_t> unsignedInteger(const YAML::Node& n, const std::string& key) {
    std::uint64_t v = 0;
    if (!n.IsScalar() || n.Tag() == "!" || n.Scalar().starts_with('-') ||
        !YAML::convert<std::uint64_t>::decode(n, v)) {
      report(n, key, "expected a non-negative integer, got " + describe(n));
      return std::nullopt;
    }
    return v;
  }

  std::optional<bool> boolean(const YAML::Node& n, const std::string& key) {
    bool v = false;
    if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<bool>::decode(n, v)) {
      report(n, key, "expected true or false, got " + describe(n));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> string(const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) {
      report(n, key, "expected a string, got " + describe(n));
      return std::nullopt;
    }
    return n.Scalar();
  }

  // Reports v above max, with the unit (may be empty) and why there is a bound; true when within.
  bool atMost(const YAML::Node& n, const std::string& key, double v, double max, std::string_view unit,
              std::string_view why) {
    if (v <= max) return true;
    std::ostringstream bound;
    bound << max;
    report(n, key, "must be at most " + bound.str() + (unit.empty() ? "" : " " + std::string(unit)) + " (" +
                       std::string(why) + "), got " + (n.IsScalar() ? n.Scalar() : describe(n)));
    return false;
  }

  // A list of exactly `count` numbers, each in `range`.
  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& key,
                                             std::size_t count, const std::string& shape,
                                             const Range& range = kAny) {
    if (!n.IsSequence() || n.size() != count) {
      report(n, key, "expected " + shape + ", got " + describe(n) +
                         (n.IsSequence() ? " of " + std::to_string(n.size()) : ""));
      return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) {
      const auto v = number(n[i], indexKey(key, i), range);
      ok = ok && v.has_value();
      out.push_back(v.value_or(0));
    }
    if (!ok) return std::nullopt;
    return out;
  }

 private:
  struct Problem {
    int line, column;
    std::string text;
  };
  std::string file_;
  std::vector<Problem> problems_;
};

// Calls read(node, key) when `name` is present in `map`.
template <class F>
void optionalKey(const YAML::Node& map, std::string_view name, const std::string& path, F&& read) {
  const YAML::Node n = map[std::string(name)];
  if (n.IsDefined()) read(n, joinKey(path, name));
}
template <class F>
void requiredKey(Reader& r, const YAML::Node& map, std::string_view name, const std::string& path,
                 F&& read) {
  const YAML::Node n = map[std::string(name)];
  if (n.IsDefined())
    read(n, joinKey(path, name));
  else
    r.report(map, joinKey(path, name), "missing (required)");
}

}  // namespace followsim::yaml
