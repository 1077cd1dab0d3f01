// checker/src/model.hpp -- the forced inverted pendulum and its step map, written from the
// equations (docs/MODEL.md, Eqs. (19)-(22) of the paper), in Arb ball arithmetic.
//
//   theta'' = k^2 theta + A (sin(W1 t + phi) + 1) - B (sin(W2 t) + 1)
//   k^2 = g/l, A = tau_l/(m l^2), B = tau_r sin(theta_h)/(m l), W_i = 2 pi f_i,
//   theta_h = 2 |theta_reset| (hip rule twice_step) or given (fixed).
// Particular solution p(t) = -(A-B)/k^2 - A/(k^2+W1^2) sin(W1 t + phi) + B/(k^2+W2^2) sin(W2 t)
// (p'' - k^2 p = forcing), so theta(t) = a cosh(kt) + b sinh(kt) + p(t) with
// a = theta0 - p(0), b = (omega0 - p'(0))/k.
// A step starts at theta0 = -theta_reset, omega0 = w; T(w) is the first t > 0 with
// theta = theta_reset, proven by omega < 0 on [0, T]; f(w) = omega(T) cos(theta_h). A freeze:
// omega reaches 0 while theta > theta_reset.
// Derivatives: every quantity is also evaluated on truncated power series (arb_poly) in one
// direction e of (w, phi); the reset time's series follows from theta(T(e), e) = theta_reset
// order by order: T_j = -[theta(T_0 + ... + T_{j-1} e^{j-1}, e)]_j / omega(T_0) (implicit
// function theorem), f = cos(theta_h) omega(T(e), e), and
// f'(w) = cos(theta_h) [cosh(kT) + alpha(T) T'(w)], T'(w) = -sinh(kT) / (k omega(T)).
#pragma once

#include <arb_poly.h>

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ball.hpp"
#include "parse.hpp"

namespace fogcheck {

/// The stance equation: ip = small angles (Eq. 11, the closed form below), ip_nonlinear = with
/// sin(theta) (Eq. 10, the validated integrator of nonlinear.hpp). prove_step, step_box and
/// step_jet dispatch on Consts::model.
enum class Model { ip, ip_nonlinear };

/// The model's parameters as balls (a parameter box is the ball hull of its two ends).
struct Params {
  Model model = Model::ip;
  Ball g, l, m, theta_reset, theta_h, f1, f2, tau_l, tau_r, phi;
  bool has_phi = false;
  bool theta_h_from_reset = false;  ///< hip rule twice_step: theta_h = -2 theta_reset (re-derive after splitting)
  std::string text;  ///< short description for messages
};

/// Parses certificate params (exact texts; optional "<name>_hi" box ends; hip_rule, clock).
/// `phi_required`: false for the cascade (phi is an unknown there).
Params params_from_json(const nlohmann::json& j, bool phi_required, const std::string& field = "params");

/// A ball containing the exact doubles' interval [a, b] (a <= b).
Ball cell_ball(double a, double b);

/// The ball x (as the exact interval of its ends) split into n covering pieces (checks.cpp).
std::vector<Ball> split_ball(const Ball& x, int n);

/// Derived constants.
struct Consts {
  Model model = Model::ip;
  Ball k, k2, A, B, a1, b2, W1, W2, phi, theta_reset, theta0, cos_th, c_over_k2;
  Ball a_hom, dp0;  ///< a = theta0 - p(0) and p'(0) (depend on phi only)
  Ball D1, D2, dA, dB;  ///< k^2 + W_i^2; dA/dtau_l = 1/(m l^2), dB/dtau_r = sin(theta_h)/(m l)
  /// along theta_reset (the step length): theta_h moves with slope s = -2 under the twice_step hip
  /// rule and 0 when fixed, so dB/dtheta_reset = s tau_r cos(theta_h)/(m l) and
  /// d cos(theta_h)/dtheta_reset = -s sin(theta_h)
  Ball dB_reset, dcos_reset;
};
Consts make_consts(const Params& p);

/// Truncated power series (length n) over Arb balls.
class Ser {
 public:
  explicit Ser(slong n = 1) : n_(n) { arb_poly_init(p_); }
  Ser(const Ball& c0, slong n) : n_(n) {
    arb_poly_init(p_);
    arb_poly_set_coeff_arb(p_, 0, c0.get());
  }
  Ser(const Ser& o) : n_(o.n_) {
    arb_poly_init(p_);
    arb_poly_set(p_, o.p_);
  }
  Ser& operator=(const Ser& o) {
    n_ = o.n_;
    arb_poly_set(p_, o.p_);
    return *this;
  }
  ~Ser() { arb_poly_clear(p_); }
  slong n() const { return n_; }
  Ball coeff(slong i) const {
    Ball b;
    arb_poly_get_coeff_arb(b.get(), p_, i);
    return b;
  }
  void set_coeff(slong i, const Ball& b) { arb_poly_set_coeff_arb(p_, i, b.get()); }
  arb_poly_struct* get() { return p_; }
  const arb_poly_struct* get() const { return p_; }

 private:
  arb_poly_t p_;
  slong n_;
};
Ser operator+(const Ser& a, const Ser& b);
Ser operator-(const Ser& a, const Ser& b);
Ser operator*(const Ser& a, const Ser& b);
Ser operator*(const Ball& s, const Ser& a);
Ser operator/(const Ser& a, const Ser& b);

/// theta, omega = theta', alpha = theta'' and sinh/cosh(kt) at time t (series) from
/// theta0 = -theta_reset, omega0 = w(e), phase phi(e).
struct FlowSer {
  Ser theta, omega, alpha, sh, ch;
  Ser b, dp, ddp;  ///< b = (w - p'(0))/k, p'(t), p''(t)
};
/// `pdir`: 2 = the series variable also moves tau_l (A = A0 + dA e), 3 = tau_r (B = B0 + dB e).
FlowSer flow(const Consts& c, const Ser& w, const Ser& phi, const Ser& t, int pdir = 0);

/// Scalar flow state (series of length 1).
struct FlowAt {
  Ball theta, omega, alpha;
};
FlowAt flow_at(const Consts& c, const Ball& w, const Ball& t);

enum class StepStatus { step, freeze, undecided };

/// The first-crossing proof for every w in the ball W (and every parameter in the balls of c).
struct StepProof {
  StepStatus status = StepStatus::undecided;
  Ball T;         ///< step: every T(w) lies here
  Ball omT;       ///< step: omega(T(w), w) (proven < 0)
  Ball t_freeze;  ///< freeze: the first zero of omega lies here (omega < 0 before, theta > theta_reset up to its end)
  std::string why;
};
/// `freeze_window`: on a freeze, tighten t_freeze (bisection and interval Newton on omega); without
/// it t_freeze is the probe cell (tA, ts) the freeze was proven on, enough for a fate (cheaper).
StepProof prove_step(const Consts& c, const Ball& W, double t_max = 30.0, bool freeze_window = true);

/// Taylor coefficients (length n) along e: w = W + dw e, phi = Phi + dphi e; coefficient i of
/// T, f, fp (= f'(w)) enclose d^i/de^i / i! over the balls. Needs the step proof (T0, omega(T0)).
struct Jet {
  Ser T, f, fp;
};
/// `dir`: 0 = along w, 1 = along phi, 2 = along tau_l, 3 = along tau_r, 4 = along theta_reset (the
/// initial angle -theta_reset, the crossing level and theta_h move together; Consts::dB_reset).
Jet step_jet(const Consts& c, const Ball& W, const StepProof& sp, slong n, int dir = 0);

/// A step over a w ball with tight enclosures (mean-value forms around the centre).
struct StepBox {
  StepStatus status = StepStatus::undecided;
  Ball T, f, df, dT, t_freeze;
  Ball omT;               ///< step: omega over (W, T) (proven < 0)
  Ball d2f;               ///< step with derivs over a ball: f'' over W
  bool has_d2f = false;
  std::string why;
};
/// `derivs`: also f' and T' (else only T and f are tight). `freeze_window`: as for prove_step.
StepBox step_box(const Consts& c, const Ball& W, bool tight = true, bool derivs = true, bool freeze_window = true);

/// A step b proven over a ball W that contains the real interval [lo, hi] (lo, hi exact points),
/// with f' of one sign on W: f is monotone on [lo, hi], so f([lo, hi]) lies in the hull of the point
/// steps' f at lo and hi (exact up to rounding; the mean-value form overestimates by about
/// (max f' - min f') rad W); with f'' of one sign (b.has_d2f) likewise f'([lo, hi]). The point steps
/// are Newton refinements inside b's T bracket. Afterwards b.f and b.df enclose f, f' over [lo, hi]
/// (not over all of W); they are only ever narrowed.
void tighten_by_ends(const Consts& c, const Ball& lo, const Ball& hi, StepBox& b);

/// Steps over the consecutive pieces [x_0, x_1], ..., [x_{n-1}, x_n] of a tiling (exact doubles,
/// increasing) with one march: the step proven over the whole [x_0, x_n] (every w steps, its
/// crossing unique in one bracket with omega < 0) holds for every piece; each tile point gets its
/// point step by Newton in that bracket (shared by the two pieces it ends). T(w) increases in w
/// (theta increases in w), so a piece's T lies in the hull of its ends' T; with f' of one sign on
/// the piece f lies in the hull of its ends' f, with f'' of one sign f' in the hull of their f'.
/// out[k] is the step of piece k with T, f, f' over [x_k, x_{k+1}], or `undecided` where the march,
/// a point step, omega < 0 over the piece, or a sign could not be proven (the caller proves that
/// piece alone). Returns false if the march over [x_0, x_n] failed (every piece undecided).
bool step_tiling(const Consts& c, const std::vector<double>& x, std::vector<StepBox>& out);

/// omega < 0 on [a, b] for every w of W (and every parameter in the balls of c), by time cells
/// (mean-value omega enclosures) halved down to width 2^-24 where not negative.
bool omega_negative_on(const Consts& c, const Ball& W, double a, double b);

/// A w ball that straddles the freezing boundary (step_box undecided): each of its points freezes
/// or steps, and the speeds the stepping points reach are enclosed without deciding which is which.
/// Time cells [t_i, t_{i+1}] from 0 until theta < theta_reset holds for every w of W; a stepping
/// point crosses theta_reset in some cell where the theta enclosure meets theta_reset, with
/// omega(T) <= 0 in that cell's omega enclosure (a crossing with omega > 0 comes after a zero of
/// omega: a freeze). Every point has crossed by the last cell (or frozen before), so
/// f(stepping points) lies in cos(theta_h) x the hull of those cells' omega <= 0.
struct StraddleBox {
  bool ok = false;          ///< the enclosure below is proven
  bool all_freeze = false;  ///< no cell admits a step: every w of W freezes
  Ball f;                   ///< ok && !all_freeze: every stepping w of W has f(w) here (f < 0 proven)
  std::string why;
};
StraddleBox straddle_box(const Consts& c, const Ball& W, double t_max = 30.0);

/// The images of a w ball along the crossing curve (docs/MODEL.md, "Crossing curve"): the flow is
/// affine in w, so the one speed crossing theta_reset at time t is w_c(t) = p'(0) + k (theta_reset -
/// p(t)) / sinh(kt) - k a coth(kt) and it crosses with Omega(t) = p'(t) + k coth(kt) (theta_reset -
/// p(t)) - k a / sinh(kt), smooth in t (no e^{kt} growth in w). A stepping w of W (first crossing
/// T, omega < 0 on [0, T]) has w = w_c(T) and f(w) = cos(theta_h) Omega(T) with Omega(T) <= 0.
/// Time cells over [0, t_e], where for t >= t_e w_c(t) lies in the tail enclosure p'(0) - k a [1,
/// coth(k t_e)] + k [-P, P] / sinh(k t_e) (P >= |theta_reset - p|), t_e = 4 doubled while the tail
/// meets W (up to 8); if it still meets W, crossings after t_e are enclosed over one period of the
/// forcing (f1 = f2 only: p(t) = p(s) for t = s + n 2 pi / W1, s in [t_e, t_e + 2 pi / W1]). A cell is
/// dropped when theta > theta_reset on it for every w of W, or w_c(cell) misses W, or Omega(cell) > 0;
/// w_c and Omega are enclosed by the mean-value form in t (order-2 series); a kept cell is halved
/// until Omega(cell) is narrower than f_tol, or than twice Omega at the cell's midpoint (the spread
/// a parameter box gives, which halving does not shrink), or the cell is 2^-20 s. Proven (ok): every w of W
/// freezes, or steps with f(w) in the union of `f` (sorted, overlapping pieces merged); empty `f`:
/// every w of W freezes.
struct CrossingImages {
  bool ok = false;
  std::vector<std::pair<double, double>> f;  ///< outward-rounded double ends
  long cells = 0;
  std::string why;
};
CrossingImages crossing_images(const Consts& c, const Ball& W, double f_tol = 2e-3, double t_max = 30.0);

/// Parameter boxes in the step's mean-value form: phi, tau_l, tau_r and theta_reset (step_jet
/// directions 1-4). `boxed_params`: does q box any of them; `box_centre`: q with those at their
/// midpoints (theta_h re-derived under the twice_step rule); `param_mv_terms`: the sums over the
/// boxed ones of df/dq_k and df'/dq_k over W x q (q_k - centre_k), from the step proof sb over
/// W x q. Then f(W; q) lies in f(W; centre) + .f, and f'(W; q) in f'(W; centre) + .fp (mean
/// value theorem in the parameters).
bool boxed_params(const Params& q);
Params box_centre(const Params& q);
struct ParamTerms {
  Ball f, fp;
};
ParamTerms param_mv_terms(const Params& q, const Params& qc, const Consts& cb, const Ball& W, const StepProof& sb);

/// The step from a point m of a ball W whose step is proven (sp): T(m) by interval Newton inside
/// sp.T with the derivative enclosure sp.omT (valid for m as it is for all of W).
StepProof refine_point(const Consts& c, const Ball& m, const StepProof& sp);

std::string to_string(StepStatus s);

}  // namespace fogcheck
