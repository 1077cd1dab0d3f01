// checker/src/report.hpp -- one output line per check; the exit code follows from the failures.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ball.hpp"
#include "parse.hpp"

namespace fogcheck {

class Report {
 public:
  /// buffered: lines are kept (for one item of a parallel loop) and printed by merge()
  explicit Report(bool buffered = false) : buffered_(buffered) {}
  void pass(const std::string& check, const std::string& what) {
    ++passed_;
    emit("confirmed: " + check + ": " + what + "\n");
  }
  /// `box`: where (the box / item the check is about), may be empty.
  void fail(const std::string& check, const std::string& box, const std::string& why) {
    failed_.push_back(check);
    emit("not confirmed: " + check + (box.empty() ? "" : " ") + box + ": " + why + "\n");
  }
  void note(const std::string& what) { emit("note: " + what + "\n"); }
  /// Takes over the lines and counts of a buffered report (in the caller's item order).
  void merge(const Report& o) {
    passed_ += o.passed_;
    failed_.insert(failed_.end(), o.failed_.begin(), o.failed_.end());
    emit(o.lines_);
  }
  bool ok() const { return failed_.empty() && passed_ > 0; }
  int passed() const { return passed_; }
  int failed() const { return static_cast<int>(failed_.size()); }

 private:
  void emit(const std::string& text) {
    if (buffered_) {
      lines_ += text;
      return;
    }
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
  }
  bool buffered_ = false;
  std::string lines_;
  int passed_ = 0;
  std::vector<std::string> failed_;
};

// ---- JSON field access (malformed -> BadInput naming the field) ----
using nlohmann::json;

inline const json& field(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw BadInput(where + "." + key + ": missing");
  return j[key];
}
inline std::string str_field(const json& j, const std::string& key, const std::string& where) {
  const json& v = field(j, key, where);
  if (!v.is_string()) throw BadInput(where + "." + key + ": must be a string");
  return v.get<std::string>();
}
inline long int_field(const json& j, const std::string& key, const std::string& where, long lo, long hi) {
  const json& v = field(j, key, where);
  if (!v.is_number_integer()) throw BadInput(where + "." + key + ": must be an integer");
  long x = v.get<long>();
  if (x < lo || x > hi)
    throw BadInput(where + "." + key + ": " + std::to_string(x) + " out of [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}
inline bool bool_field(const json& j, const std::string& key, const std::string& where) {
  const json& v = field(j, key, where);
  if (!v.is_boolean()) throw BadInput(where + "." + key + ": must be true or false");
  return v.get<bool>();
}
/// ["hex lo", "hex hi"] -> exact interval (lo <= hi, finite).
inline Interval interval_of(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_string() || !v[1].is_string())
    throw BadInput(where + ": expected [\"lo\", \"hi\"] hex-float strings");
  Interval I;
  parse_hex(I.lo(), v[0].get<std::string>(), where + "[0]");
  parse_hex(I.hi(), v[1].get<std::string>(), where + "[1]");
  if (arf_cmp(I.lo(), I.hi()) > 0) throw BadInput(where + ": lo > hi");
  return I;
}
inline std::vector<Interval> intervals_of(const json& v, const std::string& where) {
  if (!v.is_array()) throw BadInput(where + ": must be an array of [lo, hi] pairs");
  std::vector<Interval> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(interval_of(v[i], where + "[" + std::to_string(i) + "]"));
  return out;
}
inline Ball hex_ball(const json& v, const std::string& where) {
  if (!v.is_string()) throw BadInput(where + ": must be a hex-float string");
  return hex_to_ball(v.get<std::string>(), where);
}

/// The per-kind checks (each prints its lines into the report).
void check_step(const json& j, Report& r);
void check_freezing_boundary(const json& j, Report& r);
void check_periodic_orbit(const json& j, Report& r);
void check_covering(const json& j, Report& r);
void check_cascade(const json& j, Report& r);
void check_regions_csv(const std::string& text, const std::string& path, Report& r);
void check_regions_json(const json& j, Report& r);
void check_cantor(const json& j, Report& r);
void check_basin_boundary(const json& j, Report& r);

/// v1 "verdicts" / v2 "checks": every check stated "proven" must be among `confirmed`
/// (names of this kind's checks that this checker has confirmed); anything else is not confirmed.
void check_stated_checks(const json& j, const std::vector<std::string>& known, const std::vector<std::string>& confirmed,
                         Report& r);

}  // namespace fogcheck
