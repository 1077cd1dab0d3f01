// prove-step -- proves one step of the IP map (or a freeze) for a box of initial velocities w.
//
//   prove-step --w -0.42 [--w-hi -0.41] [--tau-l 5 --tau-r 35 --phi -pi/2 --theta-reset -0.1 ...]
//              [--tau-l-hi ... (parameter boxes)] [--precision BITS] [--certificate FILE]
//              [--model ip|ip-nonlinear] [--freezing-boundary [--boundary-tol 1e-10]]
//
// Claim (verdict "verified"): for every w in [w, w_hi] and every parameter in the given boxes,
// omega < 0 on [0, T(w)], theta(T(w)) = theta_reset has exactly one root there (the first heel
// strike), and T(w), f(w) = omega(T) cos(theta_h), f'(w), T'(w) lie in the printed enclosures.
// Verdict "freezes": for every w in the box, omega reaches 0 while theta > theta_reset.
// Verdict "freezing_boundary" (with --freezing-boundary: [--w, --w-hi] is then a bracket, not a box):
// point steps proven at two speeds a < b with different outcomes (a step at one, a freeze at the
// other), b - a <= --boundary-tol: the boundary between stepping and freezing speeds lies in [a, b]
// (verify_freezing_boundary, bisection of the bracket by proven point steps).
// --model ip-nonlinear: the stance equation with sin(theta) (Eq. 10), proven by the validated
// Taylor integrator (binary64 intervals only).
// Arithmetic: IntervalD (binary64, outward rounding, MPFR transcendentals) by default, or MPFI at
// --precision BITS. Exit codes: 0 proven (step or freeze), 1 not proven, 2 bad input, 3 internal.
#include <mpfr.h>

#include <cstdio>
#include <optional>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "common/ip_flags.hpp"
#include "fog/cli_flags.hpp"
#include "fog/io.hpp"
#include "fog/rigorous/certificate.hpp"
#include "fog/rigorous/verified_step.hpp"

namespace {

namespace fr = fog::rigorous;

struct Opts {
  fog::Value w = "-0.42";
  std::optional<fog::Value> w_hi;
  fog::IPParams p;
  fog::proofs::IPBox box;
  unsigned precision = 0;  // 0: IntervalD
  std::string certificate;
  int max_subdivisions = fr::VerifiedStepOptions{}.max_subdivisions;
  double t_max = fr::VerifiedStepOptions{}.t_max;
  fog::StepModel model = fog::StepModel::small_angle;
  bool boundary = false;   // --freezing-boundary: [w, w_hi] is a bracket of the freezing boundary
  double boundary_tol = 1e-10;
  int boundary_probes = 80;
};

template <class I>
std::string full_hex(const I& x, bool upper);
template <>
std::string full_hex(const fr::IntervalD& x, bool upper) {
  return fr::hex(upper ? x.upper() : x.lower());
}
template <>
std::string full_hex(const fr::IntervalMP& x, bool upper) {
  mpfi_srcptr p = x.backend().data();
  char* s = nullptr;
  mpfr_asprintf(&s, "%Ra", upper ? &p->right : &p->left);
  std::string out = s ? s : "?";
  mpfr_free_str(s);
  return out;
}

/// The parameters, the arithmetic and (if not the small-angle one) the model of the proof.
void print_context(const Opts& o, const std::string& arithmetic) {
  std::printf("parameters: g=%s l=%s m=%s theta_reset=%s f1=%s f2=%s tau_l=%s tau_r=%s phi=%s hip_rule=%s\n",
              o.p.g.text().c_str(), o.p.l.text().c_str(), o.p.m.text().c_str(), o.p.theta_reset.text().c_str(),
              o.p.f1.text().c_str(), o.p.f2.text().c_str(), o.p.tau_l.text().c_str(), o.p.tau_r.text().c_str(),
              o.p.phi.text().c_str(), fog::to_string(o.p.hip_rule).c_str());
  std::printf("arithmetic: %s\n", arithmetic.c_str());
  if (o.model != fog::StepModel::small_angle)
    std::printf("model: %s (stance equation with sin(theta), Eq. 10: validated Taylor integration)\n",
                fog::to_string(o.model).c_str());
}

/// --freezing-boundary: bisects the bracket [w, w_hi] by proven point steps (verify_freezing_boundary).
int prove_boundary(const Opts& o, const fog::IPConstants<fr::IntervalD>& c, const fr::VerifiedStepOptions& vo,
                   const std::string& arithmetic) {
  const double lo = o.w.approx(), hi = o.w_hi->approx();
  const fr::FreezingBoundary fb = fr::verify_freezing_boundary(c, lo, hi, o.boundary_tol, o.boundary_probes, vo);
  std::printf("claim: the boundary between initial speeds w whose first step is proven (a first crossing of\n"
              "       theta_reset with omega < 0 before it) and speeds proven to freeze (omega reaches 0 while\n"
              "       theta > theta_reset) lies in [a, b]: the outcome is proven at the point boxes w = a and w = b\n"
              "       and differs%s.\n",
              o.box.any() ? ", for every parameter in the boxes" : "");
  print_context(o, arithmetic);
  nlohmann::json cert = fr::certificate_header("freezing_boundary", arithmetic, 53);
  cert["claim"] =
      "the point step at w = a and the point step at w = b are proven (verified_step) with different outcomes (one "
      "a verified first crossing, the other a verified freeze): the freezing boundary lies in [a, b]";
  cert["inputs"] = {{"w", o.w.text()},
                    {"w_hi", o.w_hi->text()},
                    {"params", fog::proofs::ip_params_json(o.p, &o.box)},
                    {"arithmetic", arithmetic},
                    {"precision_bits", 53},
                    {"max_subdivisions", o.max_subdivisions},
                    {"t_max", o.t_max},
                    {"tol", o.boundary_tol},
                    {"max_probes", o.boundary_probes}};
  if (o.model != fog::StepModel::small_angle) cert["inputs"]["model"] = fog::to_string(o.model);
  const bool ok = fb.status == fr::VStatus::verified;
  cert["verdict"] = ok ? "freezing_boundary" : "not_verified";
  cert["reason"] = fb.reason;
  cert["probes"] = fb.probes;
  cert["checks"] = {{"bracket", ok ? "proven" : "not_proven"}};
  if (ok) {
    cert["boundary"] = {fr::hex(fb.a), fr::hex(fb.b)};
    cert["boundary_decimal"] = {fog::fmt_double(fb.a), fog::fmt_double(fb.b)};
    cert["outcome_a"] = fr::to_string(fb.status_a);
    cert["outcome_b"] = fr::to_string(fb.status_b);
    cert["width"] = fb.b - fb.a;
    std::printf("verdict: proven: freezing boundary in [%s, %s] = [%.17g, %.17g] (width %.3g; %s at a, %s at b)\n",
                fr::hex(fb.a).c_str(), fr::hex(fb.b).c_str(), fb.a, fb.b, fb.b - fb.a, fr::to_string(fb.status_a).c_str(),
                fr::to_string(fb.status_b).c_str());
  } else {
    std::printf("verdict: not verified\n");
  }
  std::printf("reason: %s\n", fb.reason.c_str());
  std::printf("probes: %d\n", fb.probes);
  if (!o.certificate.empty()) {
    fog::write_file_atomic(o.certificate, cert.dump(2) + "\n");
    std::printf("certificate: %s\n", o.certificate.c_str());
  }
  return ok ? 0 : 1;
}

template <class I>
int prove(const Opts& o, const std::string& arithmetic) {
  using V = fr::IV<I>;
  fog::IPRaw<I> raw = fr::boxed_raw<I>(o.p, fog::proofs::param_box(o.p, o.box));
  fog::IPConstants<I> c = fog::ip_constants(raw);
  I w = fog::Math<I>::from_value(o.w);
  if (o.w_hi) w = V::hull(w, fog::Math<I>::from_value(*o.w_hi));
  fr::VerifiedStepOptions vo;
  vo.max_subdivisions = o.max_subdivisions;
  vo.t_max = o.t_max;
  vo.model = o.model;
  if constexpr (std::is_same_v<I, fr::IntervalD>)
    if (o.boundary) return prove_boundary(o, c, vo, arithmetic);
  fr::VerifiedStep<I> r = fr::verified_step<I>(c, w, vo);

  std::string wtxt = o.w_hi ? "[" + o.w.text() + ", " + o.w_hi->text() + "]" : o.w.text();
  // the box the enclosures are proven on, exactly (at --precision its ends need more than 53 bits:
  // rounding them outward to doubles would claim the enclosures on a wider box than was proven)
  const std::string wbox = "[" + full_hex(w, false) + ", " + full_hex(w, true) + "]";
  std::printf("claim: for every w in %s (proven box %s)%s, the IP step from theta0 = -theta_reset,\n"
              "       omega0 = w either reaches theta_reset first at a unique time T(w) with omega < 0 on\n"
              "       [0, T(w)] (then T, f = omega(T) cos(theta_h), f', T' lie in the enclosures below),\n"
              "       or freezes (omega reaches 0 while theta > theta_reset).\n",
              wtxt.c_str(), wbox.c_str(), o.box.any() ? " and every parameter in the boxes" : "");
  print_context(o, arithmetic);

  nlohmann::json cert = fr::certificate_header("step", arithmetic, o.precision ? o.precision : 53);
  cert["claim"] =
      "for every w in the box and every parameter in the parameter boxes: either (verified) omega < 0 on "
      "[0, T(w)], theta(T(w)) = theta_reset with a unique root in [0, T_hi], and T(w), f(w), f'(w), T'(w) "
      "lie in the enclosures; or (freezes) omega reaches 0 while theta > theta_reset";
  cert["inputs"] = {{"w", o.w.text()},
                    {"w_hi", o.w_hi ? nlohmann::json(o.w_hi->text()) : nlohmann::json(nullptr)},
                    {"params", fog::proofs::ip_params_json(o.p, &o.box)},
                    {"arithmetic", arithmetic},
                    {"precision_bits", o.precision ? o.precision : 53},
                    {"max_subdivisions", o.max_subdivisions},
                    {"t_max", o.t_max}};
  if (o.model != fog::StepModel::small_angle) cert["inputs"]["model"] = fog::to_string(o.model);  // absent: "ip"
  cert["w_enclosure"] = {full_hex(w, false), full_hex(w, true)};  // exactly the box proven (hex at the working precision)
  cert["verdict"] = fr::to_string(r.status);
  cert["checks"] = {{"first_crossing", r.status == fr::VStatus::verified ? "proven" : "not_proven"},
                    {"freeze", r.status == fr::VStatus::freezes ? "proven" : "not_proven"}};
  cert["reason"] = r.reason;
  cert["cells"] = r.cells;
  cert["newton_iterations"] = r.newton_iterations;

  auto show = [&](const char* name, const I& x) {
    std::printf("  %-6s in [%s, %s]  (width %.3g, mid %.17g)\n", name, fr::hex(V::lo_d(x)).c_str(),
                fr::hex(V::hi_d(x)).c_str(), V::width(x), 0.5 * (V::lo_d(x) + V::hi_d(x)));
    cert["enclosures"][name] = {fr::hex(V::lo_d(x)), fr::hex(V::hi_d(x))};
    if (o.precision) cert["enclosures_full_precision"][name] = {full_hex(x, false), full_hex(x, true)};
  };
  int rc = 1;
  switch (r.status) {
    case fr::VStatus::verified:
      std::printf("verdict: proven: verified step\n");
      show("T", r.T);
      show("f", r.f);
      show("df_dw", r.df_dw);
      show("dT_dw", r.dT_dw);
      rc = 0;
      break;
    case fr::VStatus::freezes:
      std::printf("verdict: proven: freezes\n");
      show("t_freeze_window", r.t_freeze_bound);
      rc = 0;
      break;
    case fr::VStatus::not_verified: std::printf("verdict: not verified\n"); break;
    case fr::VStatus::domain_error: std::printf("verdict: not verified (domain error)\n"); break;
  }
  std::printf("reason: %s\n", r.reason.c_str());
  std::printf("cells: %d, Newton iterations: %d\n", r.cells, r.newton_iterations);
  if (!o.certificate.empty()) {
    fog::write_file_atomic(o.certificate, cert.dump(2) + "\n");
    std::printf("certificate: %s\n", o.certificate.c_str());
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"prove-step: prove one step of the IP map (or a freeze) for a box of w, rigorously.\n"
               "Exit 0: proven (step or freeze); 1: not proven; 2: bad input."};
  Opts o;
  fog::proofs::add_value_flag(app, "--w", o.w, "initial angular velocity w (lower end of the box), rad/s, < 0");
  fog::proofs::add_optional_value_flag(app, "--w-hi", o.w_hi, "upper end of the w box (default: w is a point), < 0");
  fog::proofs::add_ip_flags(app, o.p);
  fog::proofs::add_ip_box_flags(app, o.box);
  app.add_option("--precision", o.precision, "MPFI precision in bits (24..100000); default: binary64 intervals")
      ->check(CLI::Range(24u, 100000u));
  app.add_option("--certificate", o.certificate, "write a JSON certificate to this file (atomically)");
  app.add_option("--max-subdivisions", o.max_subdivisions, "bound on time cells (1..10000000)")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--t-max", o.t_max, "search horizon in s, (0, 1000]")->check(CLI::Range(1e-6, 1000.0));
  fog::flags::add_model_flag(app, o.model);
  app.add_flag("--freezing-boundary", o.boundary,
               "prove a bracket [a, b] of the freezing boundary inside [--w, --w-hi] (one end must step, the other "
               "freeze) instead of one step");
  app.add_option("--boundary-tol", o.boundary_tol, "--freezing-boundary: target width b - a, rad/s, in [1e-15, 1]")
      ->check(CLI::Range(1e-15, 1.0));
  app.add_option("--boundary-probes", o.boundary_probes, "--freezing-boundary: bound on proven point steps, in [3, 1000]")
      ->check(CLI::Range(3, 1000));
  return fog::proofs::run(app, argc, argv, [&]() -> int {
    o.p.validate();
    o.box.validate(o.p);
    if (!(o.w.compare(0) < 0)) throw fog::ParamError("w", "< 0 rad/s (walking forward)", o.w.text());
    if (o.w_hi) {
      if (!(o.w_hi->compare(0) < 0)) throw fog::ParamError("w-hi", "< 0 rad/s (walking forward)", o.w_hi->text());
      if (o.w_hi->approx() < o.w.approx()) throw fog::ParamError("w-hi", ">= --w (" + o.w.text() + ")", o.w_hi->text());
    }
    if (o.p.clock != fog::ForcingClock::per_step)
      throw fog::ParamError("clock", "per_step (the step map restarts the forcing clock at heel strike)",
                            fog::to_string(o.p.clock));
    if (o.p.hip_rule == fog::HipAngleRule::actual_at_strike)
      throw fog::ParamError("hip-rule", "twice_step or fixed (actual_at_strike is a biped rule)", "actual_at_strike");
    if (o.boundary && !o.w_hi)
      throw fog::ParamError("w-hi", "given with --freezing-boundary (the bracket [--w, --w-hi])", "missing");
    if (o.boundary && !(o.w_hi->approx() > o.w.approx()))
      throw fog::ParamError("w-hi", "> --w with --freezing-boundary (a bracket of positive width)", o.w_hi->text());
    if (o.boundary && o.precision != 0)
      throw fog::ParamError("precision", "absent with --freezing-boundary (binary64 intervals)", std::to_string(o.precision));
    if (o.model == fog::StepModel::nonlinear && o.precision != 0)
      throw fog::ParamError("precision", "absent with --model ip-nonlinear (its integrator runs in binary64 intervals)",
                            std::to_string(o.precision));
    // before the proof: an unwritable certificate is bad input, not an error after "proven"
    if (!o.certificate.empty()) fog::require_writable(o.certificate, "certificate (--certificate)");
    if (o.precision == 0)
      return prove<fr::IntervalD>(o, "IntervalD: binary64 intervals, outward rounding by error-free transformations, "
                                     "MPFR (53-bit, directed) transcendentals");
    fr::ScopedMpPrecision prec(o.precision);
    return prove<fr::IntervalMP>(o, "IntervalMP: MPFI at " + std::to_string(fr::mp_precision_bits()) + " bits");
  });
}
