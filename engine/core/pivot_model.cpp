#include "engine/core/pivot_model.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace slip {
namespace {

constexpr double kPi = 3.14159265358979323846;

// friction regime: sticking, or slipping with omega of a fixed sign
enum class Regime { kStick, kSlipPositive, kSlipNegative };

double SlipSign(Regime r) { return r == Regime::kSlipPositive ? 1.0 : -1.0; }

struct Dynamics {
  double mgd;      // [N m] m g d
  double inertia;  // [kg m^2] I_p
  double limit;    // [N m] contacts * tau_max
  double viscous;  // [N m s/rad]
  const PivotParameters* p;  // mass, d, g, contacts and the pad law

  // per-pad shear that keeps the COM on its circle: m |a_com - g| / contacts [N]; theta from upright,
  // the COM at d (sin theta, cos theta) in the plane of rotation, gravity along -y
  double PadShear(double theta, double omega, double alpha) const {
    const double d = p->com_distance;
    const double ax = d * (alpha * std::cos(theta) - omega * omega * std::sin(theta));
    const double ay = d * (-alpha * std::sin(theta) - omega * omega * std::cos(theta));
    return p->mass * std::hypot(ax, ay + p->gravity) / p->contacts;
  }

  // torsional friction of all pads [N m] (magnitude) in a state
  double PadTorsion(double theta, double omega, double alpha, bool sticking) const {
    const PivotPadContact& pad = *p->pad;
    PadPatchLoad load;
    load.normal_force = pad.normal_force;
    load.tangential_load = PadShear(theta, omega, alpha);
    load.spin_rate = omega;
    load.sticking = sticking;
    return p->contacts * pad.normal_force *
           PadTorsionPerNewton(pad.rubber, pad.static_friction, pad.patch_mean_radius, load, pad.limit_surface);
  }

  // angular acceleration while slipping with sign s (smooth in theta, omega)
  double Alpha(double theta, double omega, double s) const {
    const double gravity = mgd * std::sin(theta);
    if (p->pad && p->contacts > 0) {
      // the pads' shear depends on theta'' itself: fixed point from the frictionless acceleration
      double alpha = gravity / inertia;
      for (int i = 0; i < 8; ++i) alpha = (gravity - s * PadTorsion(theta, omega, alpha, false)) / inertia;
      return alpha;
    }
    return (gravity - s * limit - viscous * omega) / inertia;
  }

  // regime at omega == 0: stick while the pads can hold gravity, else slip the way gravity pulls
  Regime AtRest(double theta) const {
    const double g = mgd * std::sin(theta);
    const double hold = p->pad && p->contacts > 0 ? PadTorsion(theta, 0.0, 0.0, true) : limit;
    if (std::abs(g) <= hold) return Regime::kStick;
    return g > 0.0 ? Regime::kSlipPositive : Regime::kSlipNegative;
  }

  // one classic rk4 step of length h in a slip regime of sign s
  PivotState Rk4(const PivotState& y, double s, double h) const {
    const double k1t = y.omega;
    const double k1w = Alpha(y.theta, y.omega, s);
    const double k2t = y.omega + 0.5 * h * k1w;
    const double k2w = Alpha(y.theta + 0.5 * h * k1t, k2t, s);
    const double k3t = y.omega + 0.5 * h * k2w;
    const double k3w = Alpha(y.theta + 0.5 * h * k2t, k3t, s);
    const double k4t = y.omega + h * k3w;
    const double k4w = Alpha(y.theta + h * k3t, k4t, s);
    PivotState out;
    out.theta = y.theta + h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
    out.omega = y.omega + h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
    return out;
  }
};

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("SimulatePivot: " + what);
}

void CheckParameters(const PivotParameters& p) {
  Require(std::isfinite(p.mass) && p.mass > 0.0, "mass must be > 0 [kg]");
  Require(std::isfinite(p.com_distance) && p.com_distance >= 0.0, "com_distance must be >= 0 [m]");
  Require(std::isfinite(p.inertia_about_axis) && p.inertia_about_axis > 0.0,
          "inertia_about_axis must be > 0 [kg m^2]");
  // i_p = i_com + m d^2 with i_com >= 0 (small relative slack for rounding)
  const double md2 = p.mass * p.com_distance * p.com_distance;
  Require(p.inertia_about_axis >= md2 * (1.0 - 1e-12),
          "inertia_about_axis must be >= mass * com_distance^2 (it includes the parallel-axis term)");
  Require(std::isfinite(p.torsional_limit_per_contact) && p.torsional_limit_per_contact >= 0.0,
          "torsional_limit_per_contact must be >= 0 [N m]");
  Require(std::isfinite(p.viscous) && p.viscous >= 0.0, "viscous must be >= 0 [N m s/rad]");
  Require(p.contacts >= 0, "contacts must be >= 0");
  if (p.pad) {
    CheckRubberPadFriction(p.pad->rubber);
    Require(std::isfinite(p.pad->static_friction) && p.pad->static_friction > 0.0, "pad static_friction must be > 0");
    Require(std::isfinite(p.pad->normal_force) && p.pad->normal_force > 0.0, "pad normal_force must be > 0 [N]");
    Require(std::isfinite(p.pad->patch_mean_radius) && p.pad->patch_mean_radius > 0.0,
            "pad patch_mean_radius must be > 0 [m]");
    Require(p.torsional_limit_per_contact == 0.0 && p.viscous == 0.0,
            "with a pad law, torsional_limit_per_contact and viscous must be 0 (the law gives them)");
  }
  Require(std::isfinite(p.gravity) && p.gravity >= 0.0, "gravity must be >= 0 [m/s^2]");
}

// advances y by h, handling every omega == 0 event inside the step; appends event times
void Advance(const Dynamics& dyn, double t_start, double h, PivotState& y, Regime& regime,
             std::vector<double>& stop_times) {
  double done = 0.0;
  // a step holds at most a few events; the cap only guards against degenerate rounding loops
  for (int events = 0; events < 16; ++events) {
    const double rest = h - done;
    if (regime == Regime::kStick || !(rest > 0.0)) return;
    const double s = SlipSign(regime);
    const PivotState full = dyn.Rk4(y, s, rest);
    if (s * full.omega > 0.0) {
      y = full;
      return;
    }
    // omega reaches zero inside (0, rest]: bisect on the step length
    double lo = 0.0, hi = rest;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      if (s * dyn.Rk4(y, s, mid).omega > 0.0) lo = mid; else hi = mid;
    }
    y = dyn.Rk4(y, s, hi);
    y.omega = 0.0;
    done += hi;
    stop_times.push_back(t_start + done);
    regime = dyn.AtRest(y.theta);
  }
  // rounding kept producing events: treat it as at rest
  y.omega = 0.0;
  regime = Regime::kStick;
}

}  // namespace

double PivotGravityTorque(const PivotParameters& p, double theta) {
  return p.mass * p.gravity * p.com_distance * std::sin(theta);
}

double CriticalTorsionalLimit(const PivotParameters& p, double theta) {
  const double g = std::abs(PivotGravityTorque(p, theta));
  if (p.contacts <= 0) return g > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  return g / p.contacts;
}

PivotTrajectory SimulatePivot(const PivotParameters& p, double theta0, double omega0, double duration,
                              double dt) {
  CheckParameters(p);
  Require(std::isfinite(dt) && dt > 0.0, "dt must be > 0 [s]");
  Require(std::isfinite(duration) && duration >= 0.0, "duration must be >= 0 [s]");
  Require(std::isfinite(theta0) && std::isfinite(omega0), "initial state must be finite");

  const Dynamics dyn{p.mass * p.gravity * p.com_distance, p.inertia_about_axis,
                     p.contacts * p.torsional_limit_per_contact, p.viscous, &p};

  // uniform grid k * dt; the last sample lands exactly on duration
  long steps = static_cast<long>(std::ceil(duration / dt - 1e-9));
  if (steps < 1 && duration > 0.0) steps = 1;
  if (steps < 0) steps = 0;

  PivotTrajectory out;
  const std::size_t n = static_cast<std::size_t>(steps) + 1;
  out.times.reserve(n);
  out.theta.reserve(n);
  out.omega.reserve(n);
  out.sticking.reserve(n);

  // initial regime: moving the way omega0 points, else decided by the stick test
  PivotState y{theta0, omega0};
  Regime regime = omega0 > 0.0   ? Regime::kSlipPositive
                  : omega0 < 0.0 ? Regime::kSlipNegative
                                 : dyn.AtRest(theta0);

  auto record = [&](double t) {
    out.times.push_back(t);
    out.theta.push_back(y.theta);
    out.omega.push_back(y.omega);
    out.sticking.push_back(regime == Regime::kStick);
  };
  record(0.0);
  for (long k = 1; k <= steps; ++k) {
    const double t0 = static_cast<double>(k - 1) * dt;
    const double t1 = k == steps ? duration : static_cast<double>(k) * dt;
    // with a fixed gripper a stuck object stays stuck: theta and omega do not change
    Advance(dyn, t0, t1 - t0, y, regime, out.stop_times);
    record(t1);
  }
  return out;
}

double PivotTrajectory::TimeToReach(double angle) const {
  const std::size_t n = times.size();
  if (n == 0 || !std::isfinite(angle)) return std::numeric_limits<double>::quiet_NaN();
  if (theta[0] == angle) return times[0];
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double a = theta[k] - angle;
    const double b = theta[k + 1] - angle;
    if (b == 0.0) return times[k + 1];
    if ((a < 0.0) == (b < 0.0)) continue;
    // cubic hermite through (theta, omega) at both ends, root by bisection on u in [0, 1]
    const double h = times[k + 1] - times[k];
    const double m0 = h * omega[k], m1 = h * omega[k + 1];
    auto f = [&](double u) {
      const double u2 = u * u, u3 = u2 * u;
      return (2.0 * u3 - 3.0 * u2 + 1.0) * theta[k] + (u3 - 2.0 * u2 + u) * m0 +
             (-2.0 * u3 + 3.0 * u2) * theta[k + 1] + (u3 - u2) * m1 - angle;
    };
    double lo = 0.0, hi = 1.0;
    const bool lo_negative = a < 0.0;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      if ((f(mid) < 0.0) == lo_negative) lo = mid; else hi = mid;
    }
    return times[k] + 0.5 * (lo + hi) * h;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

PivotState PivotTrajectory::Final() const {
  if (times.empty()) return PivotState{};
  return PivotState{theta.back(), omega.back()};
}

double TorsionalLimitUniformDisc(double mu, double normal_force, double radius) {
  return 2.0 / 3.0 * mu * normal_force * radius;
}

double TorsionalLimitHertz(double mu, double normal_force, double radius) {
  return 3.0 * kPi / 16.0 * mu * normal_force * radius;
}

double RectangleMeanRadius(double width, double length) {
  // integral of r over one quarter [0,a]x[0,b] is
  // (2 a b c + a^3 ln((b + c)/a) + b^3 ln((a + c)/b)) / 6, c = sqrt(a^2 + b^2); divide by a b
  const double a = 0.5 * std::abs(width);
  const double b = 0.5 * std::abs(length);
  if (a == 0.0 || b == 0.0) return 0.5 * (a + b);  // a segment: mean of |x| over it
  const double c = std::sqrt(a * a + b * b);
  const double integral =
      (2.0 * a * b * c + a * a * a * std::log((b + c) / a) + b * b * b * std::log((a + c) / b)) / 6.0;
  return integral / (a * b);
}

double TorsionalLimitUniformRectangle(double mu, double normal_force, double width, double length) {
  return mu * normal_force * RectangleMeanRadius(width, length);
}

}  // namespace slip
