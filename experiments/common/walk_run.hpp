// experiments/common/walk_run.hpp -- shared output of the walking-and-freezing time-series
// experiments (fig05_biped, fig07_ip): the run summary in the '#' header, the time-series and
// events CSVs. Header-only (experiments/CMakeLists.txt makes one executable per experiments/*.cpp).
#pragma once

#include <cstdio>
#include <exception>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "run_main.hpp"
#include "fog/io.hpp"
#include "fog/simulate.hpp"

namespace fog::experiments {

/// "v0,v1,..." with fog::fmt_double.
inline std::string csv_row(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + fmt_double(v[i]);
  return s;
}

/// Appends t_end, dt and the outcome of r (end, walking_time, t_final, heel_strikes) to pl.
inline void add_run_summary(ParamList& pl, double t_end, double dt, const SimResult& r) {
  pl.push_back({"t_end", fmt_double(t_end)});
  pl.push_back({"dt", fmt_double(dt)});
  pl.push_back({"end", to_string(r.end)});
  pl.push_back({"walking_time", fmt_double(r.walking_time)});
  pl.push_back({"t_final", fmt_double(r.t_final)});
  pl.push_back({"heel_strikes", std::to_string(r.heel_strikes())});
}

/// Writes DIR/<name>.csv (t and the state columns `state`, one row per sample) and
/// DIR/<name>_events.csv (t, kind, <state>_before..., <state>_after...), both atomically, both
/// with the '#' header of pl.
inline void write_run_csvs(const std::string& dir, const std::string& name, const ParamList& pl, const SimResult& r,
                           const std::vector<std::string>& state) {
  std::string cols, before, after;
  for (const auto& s : state) {
    cols += "," + s;
    before += "," + s + "_before";
    after += "," + s + "_after";
  }
  std::ostringstream ts;
  ts << csv_param_header(name, pl) << "t" << cols << "\n";
  for (size_t i = 0; i < r.t.size(); ++i) ts << fmt_double(r.t[i]) << "," << csv_row(r.x[i]) << "\n";
  write_file_atomic(dir + "/" + name + ".csv", ts.str());
  std::ostringstream ev;
  ev << csv_param_header(name + " events", pl) << "t,kind" << before << after << "\n";
  for (auto& e : r.events) ev << fmt_double(e.t) << "," << e.kind << "," << csv_row(e.before) << "," << csv_row(e.after) << "\n";
  write_file_atomic(dir + "/" + name + "_events.csv", ev.str());
}

}  // namespace fog::experiments
