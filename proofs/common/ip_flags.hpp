// proofs/common/ip_flags.hpp -- shared command-line handling of the proof executables
// (header-only; proofs must not link fog_explore or apps/fog: the parameter flags themselves are
// fog/cli_flags.hpp, shared with `fog`).
//
//   CLI::App app{"prove-xyz: ..."};
//   fog::IPParams p;                       // defaults of docs/MODEL.md
//   fog::proofs::add_ip_flags(app, p);     // --g --l --m --theta-reset --f1 --f2 --tau-l --tau-r
//                                          // --phi --hip-rule --theta-h --clock (same as `fog`)
//   fog::proofs::IPBox box;                // optional parameter boxes: --tau-l-hi etc.
//   fog::proofs::add_ip_box_flags(app, box);
//   return fog::proofs::run(app, argc, argv, [&]() -> int { p.validate(); ... });
//
// run() maps errors to exit codes: bad flags / ParamError / std::invalid_argument -> 2 (one line
// naming the parameter), fog::proofs::NotProven -> 1, anything else -> 3. A value given as text
// is kept exactly (fog::Value): "0.1" is enclosed, never rounded; "-pi/2" is accepted.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fog/cli_flags.hpp"
#include "fog/ip_model.hpp"
#include "fog/params.hpp"
#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/interval.hpp"
#include "fog/rigorous/krawczyk.hpp"
#include "fog/value.hpp"

namespace fog::proofs {

/// The computation ran but did not prove the claim (exit code 1).
struct NotProven : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Adds a flag holding an exact Value (decimal, hex float, or multiple of pi such as -pi/2), and the
/// optional Value flag (no default: set only when given). Shared with `fog` (fog/cli_flags.hpp).
using fog::flags::add_optional_value_flag;
using fog::flags::add_value_flag;

/// Every IP parameter flag of `fog` (same names, same meaning; fog/cli_flags.hpp), bound to p
/// (defaults kept). Call p.validate() after parsing (run() does not know which params you use).
inline void add_ip_flags(CLI::App& app, IPParams& p) {
  fog::flags::add_ip_flags(app, p, "theta_h rule: twice_step (2|theta_reset|) or fixed (--theta-h)",
                           "forcing clock: per_step (the map's; the only one a step proof uses) or global");
}

/// Convenience: parameters owned by the returned pointer.
inline std::shared_ptr<IPParams> add_ip_flags(CLI::App& app) {
  auto p = std::make_shared<IPParams>();
  add_ip_flags(app, *p);
  return p;
}

/// Optional parameter boxes: the parameter ranges over the hull of its value and `<name>-hi`.
struct IPBox {
  std::optional<Value> g_hi, l_hi, m_hi, theta_reset_hi, f1_hi, f2_hi, tau_l_hi, tau_r_hi, phi_hi;
  bool any() const {
    return g_hi || l_hi || m_hi || theta_reset_hi || f1_hi || f2_hi || tau_l_hi || tau_r_hi || phi_hi;
  }
  /// Validates each upper end like its parameter (and >= the lower end); throws ParamError.
  void validate(const IPParams& p) const {
    auto chk = [&](const std::optional<Value>& hi, const Value& lo, const char* name, Value IPParams::*field) {
      if (!hi) return;
      IPParams q = p;
      q.*field = *hi;
      q.validate();
      if (hi->approx() < lo.approx())
        throw ParamError(std::string(name) + "-hi", std::string(">= --") + name + " (" + lo.text() + ")", hi->text());
    };
    chk(g_hi, p.g, "g", &IPParams::g);
    chk(l_hi, p.l, "l", &IPParams::l);
    chk(m_hi, p.m, "m", &IPParams::m);
    chk(theta_reset_hi, p.theta_reset, "theta-reset", &IPParams::theta_reset);
    chk(f1_hi, p.f1, "f1", &IPParams::f1);
    chk(f2_hi, p.f2, "f2", &IPParams::f2);
    chk(tau_l_hi, p.tau_l, "tau-l", &IPParams::tau_l);
    chk(tau_r_hi, p.tau_r, "tau-r", &IPParams::tau_r);
    chk(phi_hi, p.phi, "phi", &IPParams::phi);
  }
};

inline void add_ip_box_flags(CLI::App& app, IPBox& b) {
  add_optional_value_flag(app, "--g-hi", b.g_hi, "upper end of a g box (default: g is a point)");
  add_optional_value_flag(app, "--l-hi", b.l_hi, "upper end of an l box");
  add_optional_value_flag(app, "--m-hi", b.m_hi, "upper end of an m box");
  add_optional_value_flag(app, "--theta-reset-hi", b.theta_reset_hi, "upper end of a theta_reset box");
  add_optional_value_flag(app, "--f1-hi", b.f1_hi, "upper end of an f1 box");
  add_optional_value_flag(app, "--f2-hi", b.f2_hi, "upper end of an f2 box");
  add_optional_value_flag(app, "--tau-l-hi", b.tau_l_hi, "upper end of a tau_l box");
  add_optional_value_flag(app, "--tau-r-hi", b.tau_r_hi, "upper end of a tau_r box");
  add_optional_value_flag(app, "--phi-hi", b.phi_hi, "upper end of a phi box");
}

/// The boxes of b as the orbit engine's ParamBox: each boxed parameter ranges over
/// [lower end of the enclosure of its value, upper end of the enclosure of its -hi value] (outward:
/// the exact decimal box lies inside).
inline rigorous::ParamBox param_box(const IPParams& p, const IPBox& b) {
  using I = rigorous::IntervalD;
  rigorous::ParamBox out;
  auto put = [](std::optional<rigorous::ParamBounds>& dst, const Value& lo, const std::optional<Value>& hi) {
    if (!hi) return;
    const I a = Math<I>::from_value(lo), c = Math<I>::from_value(*hi);
    dst = rigorous::ParamBounds{std::min(a.lower(), c.lower()), std::max(a.upper(), c.upper())};
  };
  put(out.g, p.g, b.g_hi);
  put(out.l, p.l, b.l_hi);
  put(out.m, p.m, b.m_hi);
  put(out.theta_reset, p.theta_reset, b.theta_reset_hi);
  put(out.f1, p.f1, b.f1_hi);
  put(out.f2, p.f2, b.f2_hi);
  put(out.tau_l, p.tau_l, b.tau_l_hi);
  put(out.tau_r, p.tau_r, b.tau_r_hi);
  put(out.phi, p.phi, b.phi_hi);
  return out;
}

/// Exact text of every parameter (the certificates' one params object, rigorous::params_to_json),
/// plus the upper ends of the parameter boxes ("tau_l_hi": ...) when box is given.
inline nlohmann::json ip_params_json(const IPParams& p, const IPBox* box = nullptr) {
  nlohmann::json j = rigorous::params_to_json(p);
  if (box) {
    auto put = [&](const char* k, const std::optional<Value>& v) {
      if (v) j[k] = v->text();
    };
    put("g_hi", box->g_hi);
    put("l_hi", box->l_hi);
    put("m_hi", box->m_hi);
    put("theta_reset_hi", box->theta_reset_hi);
    put("f1_hi", box->f1_hi);
    put("f2_hi", box->f2_hi);
    put("tau_l_hi", box->tau_l_hi);
    put("tau_r_hi", box->tau_r_hi);
    put("phi_hi", box->phi_hi);
  }
  return j;
}

/// Parses and runs `body`, mapping errors to exit codes (see the file comment). The program
/// name prefixes every error line.
inline int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  std::string prog = argc > 0 && argv[0] ? argv[0] : "prove";
  if (auto slash = prog.find_last_of('/'); slash != std::string::npos) prog = prog.substr(slash + 1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", prog.c_str(), e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // includes ParamError
    std::fprintf(stderr, "%s: error: %s\n", prog.c_str(), e.what());
    return 2;
  }
  try {
    return body();
  } catch (const std::invalid_argument& e) {  // includes ParamError
    std::fprintf(stderr, "%s: error: %s\n", prog.c_str(), e.what());
    return 2;
  } catch (const NotProven& e) {
    std::fprintf(stderr, "%s: not proven: %s\n", prog.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", prog.c_str(), e.what());
    return 3;
  }
}

}  // namespace fog::proofs
