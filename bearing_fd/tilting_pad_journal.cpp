// Tilting-pad journal bearing: equilibrium of the journal and of every pad (damped Newton on all
// DOFs, the linearised film stiffness as Jacobian), full coefficients, pad reduction.
//
// Nondimensional state (docs/model-tilting-pad.md): lengths / C_p, forces / (mu omega R^4 / C_p^2).
// Pad k (pivot direction n_k, tangent t_k in the rotation direction) has its bore centre at
// O_k = -m_p n_k + eta_k t_k + u_k n_k, and the film on its arc is h / C_p = 1 - q_k . n(theta) with
// q_k = e - O_k the journal centre seen from the bore centre: exactly the partial-land film of the
// fixed-geometry solver, so every pad is a JournalFilm with one land and clearance C_p.
// With B_k = dq_k / dz = [I, -t_k, (-n_k)] the generalised film forces are B_k^T f_k (journal:
// f_k; pad: -t_k . f_k, the moment about the pivot over the pivot radius; radial: -n_k . f_k).
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "bearing_fd/journal_film.hpp"
#include "bearing_fd/thermal.hpp"
#include "bearing_fd/tilting_pad_journal.hpp"
#include "bearing_fd/tilting_pad_thd.hpp"

namespace bullgear::bearing_fd {
namespace {

constexpr double kPi = std::numbers::pi;

struct Pad {
  Eigen::Vector2d n, t;
  std::unique_ptr<detail::JournalFilm> film;
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // last film force on the journal (nondim)
};

double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

class PadSet {
 public:
  PadSet(const JournalBearing& b, int nc, int na, int max_active_set) : g_(*b.tilting_pad) {
    preload_ = g_.preload;
    radial_ = g_.pivot_stiffness_n_per_m > 0.0;
    per_pad_ = radial_ ? 2 : 1;
    JournalBearing land = b;
    land.tilting_pad.reset();
    land.radial_clearance_m = pad_clearance(b);
    for (int k = 0; k < g_.pads; ++k) {
      const double pivot = (g_.first_pivot_deg + 360.0 * k / g_.pads) * kPi / 180.0;
      Pad p;
      p.n = {std::cos(pivot), std::sin(pivot)};
      p.t = {-std::sin(pivot), std::cos(pivot)};
      const double center_deg = pivot * 180.0 / kPi + (0.5 - g_.pivot_offset) * g_.pad_arc_deg;
      land.lands = {JournalLand{center_deg, g_.pad_arc_deg}};
      // Pads are small non-periodic grids: the banded Cholesky factorises them ~10x faster than
      // UMFPACK (docs/performance/tilting_pad_journal.md); same solution to round-off.
      p.film = std::make_unique<detail::JournalFilm>(land, nc, na, max_active_set, FvFactorization::banded_cholesky);
      pads_.push_back(std::move(p));
    }
  }
  int dofs() const { return 2 + per_pad_ * static_cast<int>(pads_.size()); }
  int size() const { return static_cast<int>(pads_.size()); }
  Pad& pad(int k) { return pads_[static_cast<std::size_t>(k)]; }
  bool radial() const { return radial_; }
  int eta_index(int k) const { return 2 + per_pad_ * k; }
  int u_index(int k) const { return 2 + per_pad_ * k + 1; }

  Eigen::Vector2d q_of(int k, const Eigen::VectorXd& z) const {
    const Pad& p = pads_[static_cast<std::size_t>(k)];
    Eigen::Vector2d q = z.head<2>() + preload_ * p.n - z[eta_index(k)] * p.t;
    if (radial_) q -= z[u_index(k)] * p.n;
    return q;
  }
  // dq_k / dz restricted to the journal and pad k's own DOFs (2 x (2 + per_pad)).
  Eigen::MatrixXd b_of(int k) const {
    const Pad& p = pads_[static_cast<std::size_t>(k)];
    Eigen::MatrixXd b(2, 2 + per_pad_);
    b.leftCols<2>().setIdentity();
    b.col(2) = -p.t;
    if (radial_) b.col(3) = -p.n;
    return b;
  }
  std::vector<int> index_of(int k) const {
    std::vector<int> idx = {0, 1, eta_index(k)};
    if (radial_) idx.push_back(u_index(k));
    return idx;
  }
  // Smallest film over all pads (C_p units) at state z.
  double min_film(const Eigen::VectorXd& z) const {
    double m = 1e300;
    for (int k = 0; k < size(); ++k) m = std::min(m, pads_[static_cast<std::size_t>(k)].film->min_film(q_of(k, z)));
    return m;
  }
  // Adds B_k^T M_k B_k of every pad into the full matrix.
  void scatter(int k, const Eigen::Matrix2d& local, Eigen::MatrixXd& full) const {
    const Eigen::MatrixXd b = b_of(k);
    const Eigen::MatrixXd m = b.transpose() * local * b;
    const std::vector<int> idx = index_of(k);
    for (std::size_t r = 0; r < idx.size(); ++r)
      for (std::size_t c = 0; c < idx.size(); ++c) full(idx[r], idx[c]) += m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
  }

 private:
  TiltingPadGeometry g_;
  double preload_ = 0.0;
  bool radial_ = false;
  int per_pad_ = 1;
  std::vector<Pad> pads_;
};

}  // namespace

double pad_clearance(const JournalBearing& bearing) {
  const double mp = bearing.tilting_pad ? bearing.tilting_pad->preload : 0.0;
  return bearing.radial_clearance_m / (1.0 - mp);
}

namespace {
// fixed != nullptr: the journal is held at *fixed (C_p units) and only the pads are equilibrated;
// the film force and state are returned through *film_state.
//
// The equilibrium is first solved on a grid half as fine in both directions (the predictor, itself
// recursive while every pad keeps >= kMinPredictorPadNodes nodes per direction), equilibrium only;
// its state z (journal and pad tilts) starts the Newton iteration on the real grid, which then
// needs no pad settling (docs/performance/tilting_pad_journal.md). If that iteration fails, the
// point is solved again from the ordinary start: the predictor changes the cost, never the answer
// beyond the equilibrium tolerance. end_z (optional) receives the converged state; with
// coefficients = false the function returns right after the equilibrium.
constexpr int kMinPredictorPadNodes = 6;

JournalResult solve_impl(const JournalBearing& bearing, const JournalOperatingPoint& point,
                         const JournalOptions& options, const JournalWarmStart* warm_start,
                         const Eigen::Vector2d* fixed, JournalFilmState* film_state, bool use_predictor = true,
                         Eigen::VectorXd* end_z = nullptr, bool coefficients = true,
                         detail::TiltingPadThdStep* thd_step = nullptr) {
  validate(bearing);
  if (!bearing.tilting_pad) throw InputError("geometry", "not a tilting-pad bearing");
  const TiltingPadGeometry& g = *bearing.tilting_pad;
  check_range("speed_rpm", point.speed_rpm, Range::positive());
  check_range("load_n", point.load_n, Range::positive());
  check_range("load_angle_rad", point.load_angle_rad, Range::any());
  check_range("max_eccentricity", options.max_eccentricity, {0.0, 1.0, true, true});
  check_range("force_tolerance", options.force_tolerance, Range::positive());
  check_range("perturbation", options.perturbation, {0.0, 0.1, true, false});
  check_range("whirl_ratio", options.whirl_ratio, {0.0, 100.0, false, false});
  const int nc = options.n_circumferential > 0
                     ? options.n_circumferential
                     : (bearing.grid_circumferential > 0 ? bearing.grid_circumferential : kDefaultGridCircumferential);
  const int na = options.n_axial > 0 ? options.n_axial : (bearing.grid_axial > 0 ? bearing.grid_axial : kDefaultGridAxial);
  check_int_range("grid.circumferential", nc, 8, 4000);
  check_int_range("grid.axial", na, 2, 4000);

  const double cp = pad_clearance(bearing), cb = bearing.radial_clearance_m;
  const double radius = 0.5 * bearing.diameter_m;
  const double omega = point.speed_rpm * 2.0 * kPi / 60.0;
  // Coupled effective temperature (thd_step->coupled): mu, and with it f0, w_bar and kappa, follow
  // the heat balance of the last evaluated state; otherwise constant.
  const ThermalSpec* coupled = thd_step != nullptr ? thd_step->coupled : nullptr;
  double mu = bearing.viscosity_pa_s;
  double f0 = mu * omega * std::pow(radius, 4) / (cp * cp);
  double w_bar = point.load_n / f0;
  const double alpha = point.load_angle_rad;
  const Eigen::Vector2d u_load(std::cos(alpha), std::sin(alpha));
  double kappa = g.pivot_stiffness_n_per_m * cp / f0;

  PadSet pads(bearing, nc, na, options.max_active_set_iterations);
  const int nd = pads.dofs();
  // thd (tilting_pad_thd.hpp): every pad's film at the frozen field of the Picard loop.
  if (thd_step != nullptr && thd_step->thd != nullptr && thd_step->thd->has_field())
    for (int k = 0; k < pads.size(); ++k) thd_step->thd->apply(k, *pads.pad(k).film);
  JournalResult res;
  res.grid_circumferential = nc;
  res.grid_axial = pads.pad(0).film->grid_axial();
  res.sommerfeld_number = bearing.viscosity_pa_s * (point.speed_rpm / 60.0) * bearing.length_m * bearing.diameter_m /
                          point.load_n * std::pow(radius / cb, 2);

  detail::FilmEvaluation counts;
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  // Power (per unit viscosity) and flows of the whole bearing at the pads' last solves.
  auto state_flows = [&]() {
    detail::TiltingPadHeatFlows h;
    for (int k = 0; k < pads.size(); ++k) {
      const detail::JournalFilmPerformance fp = pads.pad(k).film->performance();
      h.power_w_per_pa_s += fp.power;
      h.inlet_flow_m3_per_s += fp.inlet_flow;
      h.side_leakage_m3_per_s += fp.side_leakage;
      h.trailing_flow_m3_per_s += fp.trailing_flow;
    }
    const double flow_scale = omega * radius * radius * cp / 12.0;
    h.power_w_per_pa_s *= omega * omega * std::pow(radius, 4) / cp;
    h.inlet_flow_m3_per_s *= flow_scale;
    h.side_leakage_m3_per_s *= flow_scale;
    h.trailing_flow_m3_per_s *= flow_scale;
    return h;
  };
  // Coupled: the heat balance of the state just solved (fixed_film_effective_temperature: the flows
  // are the state's, the power is proportional to mu; no film solve) sets the viscosity.
  double heat_t = coupled != nullptr ? coupled->supply_temperature_c : 0.0;
  int heat_balances = 0;
  std::string heat_failure;
  auto heat_balance_of_state = [&]() {
    const detail::TiltingPadHeatFlows h = state_flows();
    FilmHeatInput in;
    in.inlet_flow_m3_per_s = h.inlet_flow_m3_per_s;
    in.side_leakage_m3_per_s = h.side_leakage_m3_per_s;
    in.trailing_flow_m3_per_s = h.trailing_flow_m3_per_s;
    in.has_trailing_edge = true;  // every pad has one
    const EffectiveTemperatureResult et = fixed_film_effective_temperature(*coupled, h.power_w_per_pa_s, in);
    ++heat_balances;
    if (!et.converged) {
      heat_failure = et.message;  // the viscosity stays; the caller falls back to the nested loop
      return;
    }
    heat_failure.clear();
    heat_t = et.balance.effective_temperature_c;
    mu = coupled->oil.dynamic_viscosity_pa_s(heat_t);
    f0 = mu * omega * std::pow(radius, 4) / (cp * cp);
    w_bar = point.load_n / f0;
    kappa = g.pivot_stiffness_n_per_m * cp / f0;
  };
  // Generalised force residual of state z; false if a film would close.
  // Relative position of each pad's last film solve (a repeated state is not solved again).
  std::vector<Eigen::Vector2d> solved_at(static_cast<std::size_t>(pads.size()), Eigen::Vector2d::Constant(1e300));
  // The residual of state z from the pads' last solves (at z).
  auto assemble_residual = [&](const Eigen::VectorXd& z, Eigen::VectorXd& r) {
    r = Eigen::VectorXd::Zero(nd);
    r.head<2>() = w_bar * u_load;
    for (int k = 0; k < pads.size(); ++k) {
      const Pad& p = pads.pad(k);
      r.head<2>() += p.force;
      r[pads.eta_index(k)] = -p.t.dot(p.force);
      if (pads.radial()) r[pads.u_index(k)] = -p.n.dot(p.force) - kappa * z[pads.u_index(k)];
    }
  };
  auto residual = [&](const Eigen::VectorXd& z, Eigen::VectorXd& r) {
    if (!(pads.min_film(z) > 0.0)) return false;
    for (int k = 0; k < pads.size(); ++k) {
      Pad& p = pads.pad(k);
      solved_at[static_cast<std::size_t>(k)] = pads.q_of(k, z);
      const detail::FilmEvaluation e = p.film->solve(pads.q_of(k, z), zero);
      counts.active_set_iterations += e.active_set_iterations;
      counts.factorizations += e.factorizations;
      counts.converged = counts.converged && e.converged;
      p.force = e.force;
    }
    if (coupled != nullptr) heat_balance_of_state();
    assemble_residual(z, r);
    return true;
  };
  auto jacobian = [&](const Eigen::VectorXd& /*z*/) {  // -K_full at the films' current state
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(nd, nd);
    for (int k = 0; k < pads.size(); ++k) {
      pads.scatter(k, pads.pad(k).film->dforce_dq(), j);
      if (pads.radial()) j(pads.u_index(k), pads.u_index(k)) -= kappa;
    }
    return j;
  };

  // Start: warm start, else a third of the clearance along the load, pads untilted.
  Eigen::VectorXd z = Eigen::VectorXd::Zero(nd);
  {
    double eps0 = 0.3, phi0 = 0.0;
    if (warm_start != nullptr && warm_start->eccentricity_ratio > 0.0 && warm_start->eccentricity_ratio < 1.5 &&
        std::isfinite(warm_start->attitude_angle_rad)) {
      eps0 = warm_start->eccentricity_ratio;
      phi0 = warm_start->attitude_angle_rad;
    }
    z.head<2>() = eps0 * (cb / cp) * Eigen::Vector2d(std::cos(alpha + phi0), std::sin(alpha + phi0));
  }
  // The journal may not close any film below this (C_p units): the capacity limit.
  const double film_floor = (1.0 - options.max_eccentricity) * cb / cp;
  if (!(pads.min_film(z) > film_floor)) z.head<2>().setZero();

  // One pad's tilt on its own (journal and radial pivot held): the load-carrying root of the
  // moment, where the tangential force on the pad g(eta) changes from + to - with pressure on
  // the pad. Increasing eta opens the film towards the trailing edge; far enough every point of
  // the pad diverges, p = 0 and g = 0 identically: that plateau is an equilibrium only for a pad
  // that cannot carry load (g > 0 wherever it has pressure). Returns false if the pad is unloaded.
  auto pad_g = [&](int k, Eigen::VectorXd& zz, double eta, bool& pressure) {
    zz[pads.eta_index(k)] = eta;
    Pad& p = pads.pad(k);
    const Eigen::Vector2d q = pads.q_of(k, zz);
    if (q == solved_at[static_cast<std::size_t>(k)]) {  // the film is already in this state
      pressure = p.force.norm() > 1e-14 * (w_bar + 1.0);
      return -p.t.dot(p.force);
    }
    solved_at[static_cast<std::size_t>(k)] = q;
    const detail::FilmEvaluation e = p.film->solve(pads.q_of(k, zz), zero);
    counts.active_set_iterations += e.active_set_iterations;
    counts.factorizations += e.factorizations;
    counts.converged = counts.converged && e.converged;
    p.force = e.force;
    pressure = e.force.norm() > 1e-14 * (w_bar + 1.0);
    return -p.t.dot(e.force);
  };
  auto film_ok = [&](int k, Eigen::VectorXd& zz, double eta) {
    const double old = zz[pads.eta_index(k)];
    zz[pads.eta_index(k)] = eta;
    const bool ok = pads.pad(k).film->min_film(pads.q_of(k, zz)) > film_floor;
    zz[pads.eta_index(k)] = old;
    return ok;
  };
  auto settle_pad = [&](int k, Eigen::VectorXd& zz) {
    const int i = pads.eta_index(k);
    const double eta0 = zz[i];
    bool pr = false;
    double g0 = pad_g(k, zz, eta0, pr);
    // Fast path: Newton on the pad alone while it stays on the load-carrying branch (pressure,
    // negative moment slope dg/deta = t^T (df/dq) t, |g| decreasing); else bracket from eta0.
    {
      Pad& p = pads.pad(k);
      double eta = eta0, g = g0;
      bool on_branch = pr;
      for (int it = 0; it < 8 && on_branch; ++it) {
        if (std::abs(g) < 1e-3 * p.force.norm()) return true;
        const double slope = p.t.dot(p.film->dforce_dq() * p.t);
        if (!(slope < 0.0)) break;
        double step = -g / slope;
        const double room = 0.5 * p.film->min_film(pads.q_of(k, zz));
        step = std::clamp(step, -room, room);
        double trial = eta + step;
        while (!film_ok(k, zz, trial) && std::abs(trial - eta) > 1e-12) trial = 0.5 * (trial + eta);
        bool pr_new = false;
        const double g_new = pad_g(k, zz, trial, pr_new);
        if (!pr_new || !(std::abs(g_new) < std::abs(g))) {
          on_branch = false;
          break;
        }
        eta = trial;
        g = g_new;
      }
      if (on_branch && std::abs(g) < 1e-3 * p.force.norm()) return true;
      g0 = pad_g(k, zz, eta0, pr);
    }
    double lo = 0, hi = 0, glo = 0, ghi = 0;  // bracket: g(lo) > 0 > g(hi)
    // The root is typically a tilt of a third of the pad's film (more converging).
    double step = 0.3 * pads.pad(k).film->min_film(pads.q_of(k, zz));
    if (!pr || g0 < 0.0) {  // root below: march down (more converging) until g > 0
      hi = eta0;
      ghi = pr ? g0 : -0.0;
      double eta = eta0;
      bool found = false, seen_negative = pr;
      for (int it = 0; it < 60; ++it) {
        double trial = eta - step;
        while (!film_ok(k, zz, trial) && trial < eta - 1e-12) trial = 0.5 * (trial + eta);
        if (!(trial < eta - 1e-12)) break;
        const double g = pad_g(k, zz, trial, pr);
        if (pr && g > 0.0) {
          if (!seen_negative) break;  // pressure appears with g > 0: an unloaded pad
          lo = trial;
          glo = g;
          found = true;
          break;
        }
        if (pr) {
          seen_negative = true;
          hi = trial;
          ghi = g;
        }
        eta = trial;
        step *= 2.0;
      }
      if (!found) {
        pad_g(k, zz, eta0, pr);
        return false;
      }
    } else {  // g > 0: root above, before the pressure vanishes
      lo = eta0;
      glo = g0;
      double eta = eta0;
      bool found = false;
      for (int it = 0; it < 60; ++it) {
        double trial = eta + step;
        while (!film_ok(k, zz, trial) && trial > eta + 1e-12) trial = 0.5 * (trial + eta);
        if (!(trial > eta + 1e-12)) break;
        const double g = pad_g(k, zz, trial, pr);
        if (!pr) {  // pressure gone before the moment changed sign: an unloaded pad at the plateau
          hi = trial;
          ghi = 0.0;
          break;
        }
        if (g < 0.0) {
          hi = trial;
          ghi = g;
          found = true;
          break;
        }
        lo = trial;
        glo = g;
        eta = trial;
        step *= 1.6;
      }
      if (!found) {
        // Settle at the plateau edge (the pad carries nothing there).
        if (hi != 0.0 || !pr) {
          pad_g(k, zz, hi, pr);
          return false;
        }
        pad_g(k, zz, eta0, pr);
        return false;
      }
    }
    // Safeguarded Newton on the bracket (bisection whenever the Newton step leaves it); the
    // slope comes with the film's last solve (a back-substitution, no factorisation).
    double eta = lo;
    double g = pad_g(k, zz, eta, pr);
    for (int it = 0; it < 40; ++it) {
      // Loose on purpose: the Newton iteration on all DOFs finishes the job quadratically.
      if ((pr && std::abs(g) < 1e-3 * pads.pad(k).force.norm()) || hi - lo < 1e-9) break;
      const double slope = pr ? pads.pad(k).t.dot(pads.pad(k).film->dforce_dq() * pads.pad(k).t) : 0.0;
      double next = slope < 0.0 ? eta - g / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      eta = next;
      g = pad_g(k, zz, eta, pr);
      if (pr && g > 0.0) lo = eta;
      else hi = eta;
    }
    (void)glo;
    (void)ghi;
    return true;
  };

  // Unloaded pads (p = 0 over the whole pad) feel no moment at any tilt past the edge of the p = 0
  // plateau, so the equilibrium leaves their tilt undetermined, and the path of the iteration
  // would decide their film, flows and friction. They are put at the edge itself, where the film
  // just stops converging anywhere on the pad (an unloaded pad pushed towards converging tilts
  // back to it). The film h = 1 - q.n(theta) diverges over the whole arc [lead, trail] iff the
  // direction phi of q (the thinnest film) lies in [trail - 180 deg, lead]; q = a - eta t moves
  // along a line, and increasing eta enters that range through phi = lead when the journal
  // approaches the pad (a.n > 0) and through phi = trail - 180 deg when it recedes: the edge is
  // the eta at which q is parallel to the leading-edge (resp. trailing-edge) direction.
  // Returns whether a pad moved.
  auto place_unloaded = [&](Eigen::VectorXd& zs) {
    bool moved = false;
    for (int k = 0; k < pads.size(); ++k) {
      Pad& p = pads.pad(k);
      if (p.force.norm() > 1e-14 * (w_bar + 1.0)) continue;
      Eigen::VectorXd zt = zs;
      zt[pads.eta_index(k)] = 0.0;
      const Eigen::Vector2d a = pads.q_of(k, zt);
      const double pivot = std::atan2(p.n[1], p.n[0]);
      const double arc = g.pad_arc_deg * kPi / 180.0;
      const bool approach = a.dot(p.n) > 0.0;
      const double edge = approach ? pivot - g.pivot_offset * arc : pivot + (1.0 - g.pivot_offset) * arc;
      const Eigen::Vector2d u(std::cos(edge), std::sin(edge)), u_perp(-std::sin(edge), std::cos(edge));
      const double den = p.t.dot(u_perp);  // cos(edge - pivot) > 0: both edges lie within 90 deg
      if (!(den > 0.0)) continue;
      zt[pads.eta_index(k)] = a.dot(u_perp) / den;
      const Eigen::Vector2d q = pads.q_of(k, zt);
      if (!((approach ? 1.0 : -1.0) * q.dot(u) >= 0.0) || !(p.film->min_film(q) > film_floor)) continue;
      const detail::FilmEvaluation ev = p.film->solve(q, zero);
      counts.active_set_iterations += ev.active_set_iterations;
      counts.factorizations += ev.factorizations;
      solved_at[static_cast<std::size_t>(k)] = q;  // pad_g's record of the film's state
      if (ev.force.norm() > 1e-14 * (w_bar + 1.0)) {  // not pressure-free after all: keep the tilt found
        p.film->solve(pads.q_of(k, zs), zero);
        solved_at[static_cast<std::size_t>(k)] = pads.q_of(k, zs);
        continue;
      }
      if (zs[pads.eta_index(k)] != zt[pads.eta_index(k)]) moved = true;
      zs[pads.eta_index(k)] = zt[pads.eta_index(k)];
      p.force = ev.force;
    }
    return moved;
  };

  Eigen::VectorXd r;
  if (fixed != nullptr) {
    z.head<2>() = *fixed;
    if (!(pads.min_film(z) > 0.0))
      throw InputError("y_m, z_m", "journal centre closes a pad film (the journal must stay inside every pad)");
    // Pads are independent with the journal held; a pivot spring is iterated to its deflection.
    for (int pass = 0; pass < (pads.radial() ? 60 : 1); ++pass) {
      for (int k = 0; k < pads.size(); ++k) settle_pad(k, z);
      if (!pads.radial()) break;
      double change = 0.0;
      for (int k = 0; k < pads.size(); ++k) {
        const double u = -pads.pad(k).n.dot(pads.pad(k).force) / kappa;
        change = std::max(change, std::abs(u - z[pads.u_index(k)]));
        z[pads.u_index(k)] = 0.5 * (z[pads.u_index(k)] + u);
      }
      if (change < 1e-12) break;
    }
    residual(z, r);
    Eigen::Vector2d total = Eigen::Vector2d::Zero();
    double pmax = 0.0, hmin = 1e300;
    for (int k = 0; k < pads.size(); ++k) {
      total += pads.pad(k).force;
      pmax = std::max(pmax, pads.pad(k).film->max_pressure());
      hmin = std::min(hmin, pads.pad(k).film->min_film(pads.q_of(k, z)));
    }
    film_state->force_y_n = total[0] * f0;
    film_state->force_z_n = total[1] * f0;
    film_state->max_pressure_pa = pmax * f0 / (radius * radius);
    film_state->min_film_thickness_m = hmin * cp;
    film_state->converged = counts.converged;
    res.converged = counts.converged;
    return res;
  }
  // Predictor: the same equilibrium on the half grid, started like this one.
  bool predicted = false;
  const int pad_nodes = static_cast<int>(std::lround(nc * g.pad_arc_deg / 360.0));
  if (thd_step != nullptr && thd_step->start_z != nullptr && thd_step->start_z->size() == nd &&
      pads.min_film(*thd_step->start_z) > film_floor) {
    z = *thd_step->start_z;  // the previous Picard iteration's state (a failure falls back as below)
    predicted = true;
  } else if (use_predictor && pad_nodes / 2 >= kMinPredictorPadNodes && na / 2 >= kMinPredictorPadNodes) {
    JournalOptions coarse = options;
    coarse.n_circumferential = nc / 2;
    coarse.n_axial = na / 2;
    // Its error against this grid is O(1 %): a tighter coarse equilibrium buys nothing here.
    coarse.force_tolerance = std::max(options.force_tolerance, 1e-6);
    Eigen::VectorXd zc;
    detail::TiltingPadThdStep coarse_step;  // coupled: the predictor is coupled too
    coarse_step.coupled = coupled;
    const JournalResult rc = solve_impl(bearing, point, coarse, warm_start, nullptr, nullptr, true, &zc, false,
                                        coupled != nullptr ? &coarse_step : nullptr);
    counts.active_set_iterations += rc.active_set_iterations;
    counts.factorizations += rc.factorizations;
    if (rc.converged && zc.size() == nd && pads.min_film(zc) > film_floor) {
      z = zc;
      predicted = true;
    }
  }
  if (!predicted)
    for (int k = 0; k < pads.size(); ++k) settle_pad(k, z);
  residual(z, r);
  double rnorm = r.norm() / w_bar;
  int at_limit = 0;
  bool capacity_exceeded = false;
  // Coupled: the residual's journal rows w_bar(z) u + F(z) have the Jacobian dF/dz + u grad(w_bar)^T;
  // grad(w_bar) (through the temperature's dependence on the state) is not available from the films,
  // so it is estimated by Broyden rank-one updates from the accepted steps (from 0, the isothermal
  // Jacobian), as the fixed-geometry journal's coupled equilibrium. Only the path changes.
  Eigen::VectorXd grad_w = Eigen::VectorXd::Zero(nd);
  // Coupled: placing the unloaded pads (below) changes their flows and power, so the balance and the
  // equilibrium are re-solved from the placed state until placing changes nothing the residual sees.
  constexpr int kCoupledPlacementRounds = 6;
  for (int round = 0;; ++round) {
  for (int it = 0;; ++it) {
    if (rnorm < options.force_tolerance) {
      res.converged = true;
      break;
    }
    if (it >= options.max_equilibrium_iterations) {
      res.message = "equilibrium did not converge in " + std::to_string(it) + " Newton iterations (residual " +
                    format_number(rnorm) + " of the load)";
      break;
    }
    ++res.equilibrium_iterations;
    Eigen::MatrixXd j = jacobian(z);
    // Pads without pressure (unloaded) keep their tilt: their rows are zero. A pad whose moment
    // slope has the wrong sign is off the load-carrying branch: it is settled on its own below.
    std::vector<int> active;
    std::vector<int> unsettled;
    const double scale = j.topLeftCorner<2, 2>().cwiseAbs().maxCoeff() + 1e-300;
    for (int i = 0; i < nd; ++i) {
      if (i < 2 || (pads.radial() && (i - 2) % 2 == 1)) {
        active.push_back(i);
        continue;
      }
      if (j(i, i) < -1e-12 * scale)
        active.push_back(i);
      else if (std::abs(r[i]) > 1e-3 * options.force_tolerance * w_bar)
        unsettled.push_back((i - 2) / (pads.radial() ? 2 : 1));
    }
    if (coupled != nullptr) j.topRows<2>() += u_load * grad_w.transpose();
    const int na_ = static_cast<int>(active.size());
    Eigen::MatrixXd ja(na_, na_);
    Eigen::VectorXd ra(na_);
    for (int a = 0; a < na_; ++a) {
      ra[a] = r[active[static_cast<std::size_t>(a)]];
      for (int b2 = 0; b2 < na_; ++b2)
        ja(a, b2) = j(active[static_cast<std::size_t>(a)], active[static_cast<std::size_t>(b2)]);
    }
    const Eigen::VectorXd da = ja.fullPivLu().solve(-ra);
    Eigen::VectorXd step = Eigen::VectorXd::Zero(nd);
    for (int a = 0; a < na_; ++a) step[active[static_cast<std::size_t>(a)]] = da[a];
    if (!step.allFinite()) {
      step.setZero();
      step.head<2>() = 0.05 * u_load;
    }
    // Keep every film open: no step may close more than half of the thinnest remaining film, and
    // none may go below the capacity floor (repeatedly hitting it = load beyond the capacity).
    double lambda = 1.0;
    const double h_now = pads.min_film(z);
    bool clamped = false;
    for (int k = 0; k < 40; ++k) {
      const double h_new = pads.min_film(z + lambda * step);
      if (h_new >= std::max(0.5 * h_now, film_floor)) break;
      if (h_new < film_floor && h_now <= 1.05 * film_floor) clamped = true;
      lambda *= 0.5;
    }
    at_limit = clamped ? at_limit + 1 : 0;
    if (at_limit >= 3) {
      capacity_exceeded = true;
      break;
    }
    std::vector<bool> had_pressure;
    for (int k = 0; k < pads.size(); ++k) had_pressure.push_back(pads.pad(k).force.norm() > 1e-14 * (w_bar + 1.0));
    auto lost_pressure = [&]() {
      for (int k = 0; k < pads.size(); ++k)
        if (had_pressure[static_cast<std::size_t>(k)] && !(pads.pad(k).force.norm() > 1e-14 * (w_bar + 1.0))) return true;
      return false;
    };
    const Eigen::VectorXd z_before = z;
    const double w_bar_before = w_bar;
    Eigen::VectorXd z_new = z + lambda * step, r_new;
    bool ok = residual(z_new, r_new) && !lost_pressure();
    double rn_new = ok ? r_new.norm() / w_bar : 1e300;
    for (int k = 0; k < 12 && !(rn_new < (1.0 - 1e-4 * lambda) * rnorm) && unsettled.empty(); ++k) {
      lambda *= 0.5;
      z_new = z + lambda * step;
      ok = residual(z_new, r_new) && !lost_pressure();
      rn_new = ok ? r_new.norm() / w_bar : 1e300;
    }
    if (!ok) {
      if (!residual(z, r)) break;  // back to the last valid state
      for (int k = 0; k < pads.size(); ++k) settle_pad(k, z);
      residual(z, r);
      rnorm = r.norm() / w_bar;
      continue;
    }
    z = z_new;
    for (int k : unsettled) settle_pad(k, z);
    if (!unsettled.empty()) residual(z, r_new);
    r = r_new;
    rnorm = r.norm() / w_bar;
    if (coupled != nullptr) {
      // The unloaded pads' tilts are free (no moment) but their flows and power are not: kept at
      // their plateau edge (as after convergence) so that the balance sees the state it converges to.
      if (place_unloaded(z)) {
        heat_balance_of_state();
        assemble_residual(z, r);
        rnorm = r.norm() / w_bar;
      }
      const Eigen::VectorXd dz = z - z_before;
      const double dz2 = dz.squaredNorm();
      if (dz2 > 0.0) grad_w += ((w_bar - w_bar_before) - grad_w.dot(dz)) / dz2 * dz;
    }
  }
  if (coupled == nullptr || !res.converged || capacity_exceeded) break;
  if (!place_unloaded(z)) break;
  residual(z, r);  // the placed pads' flows and power: a new balance, a new load parameter
  rnorm = r.norm() / w_bar;
  if (rnorm < options.force_tolerance) break;
  res.converged = false;
  if (round + 1 >= kCoupledPlacementRounds) {
    res.message = "effective temperature: placing the unloaded pads did not settle in " +
                  std::to_string(kCoupledPlacementRounds) + " rounds (residual " + format_number(rnorm) + " of the load)";
    break;
  }
  }
  if (thd_step != nullptr) {
    thd_step->temperature_c = heat_t;
    thd_step->heat_balances = heat_balances;
    thd_step->coupled_newton = res.equilibrium_iterations;
    thd_step->heat_message = heat_failure;
  }
  if (predicted && !res.converged) {
    // The predicted start failed on this grid (including a capacity limit hit on the way): the
    // ordinary start, without predictor, decides.
    detail::TiltingPadThdStep cold;
    if (thd_step != nullptr) {
      cold = *thd_step;
      cold.start_z = nullptr;
    }
    JournalResult again = solve_impl(bearing, point, options, warm_start, nullptr, nullptr, false, end_z, coefficients,
                                     thd_step != nullptr ? &cold : nullptr);
    if (thd_step != nullptr) {  // its outputs (change; coupled: the balance)
      cold.start_z = thd_step->start_z;
      *thd_step = cold;
    }
    again.active_set_iterations += counts.active_set_iterations;
    again.factorizations += counts.factorizations;
    return again;
  }
  if (!res.converged) residual(z, r);  // films at the reported state
  if (end_z != nullptr) *end_z = z;

  const Eigen::Vector2d e = z.head<2>();
  res.force_residual = rnorm;
  res.eccentricity_ratio = e.norm() * cp / cb;
  res.attitude_angle_rad = wrap_pi(std::atan2(e[1], e[0]) - alpha);
  res.journal_y_m = e[0] * cp;
  res.journal_z_m = e[1] * cp;
  if (capacity_exceeded) {
    Eigen::Vector2d total = Eigen::Vector2d::Zero();
    for (int k = 0; k < pads.size(); ++k) total += pads.pad(k).force;
    res.capacity_n = std::max(1e-300, -total.dot(u_load) * f0);
    res.converged = false;
    res.message = "load exceeds capacity: the load " + format_number(point.load_n) +
                  " N would close a pad film below " + format_number(1.0 - options.max_eccentricity) +
                  " C_b; the load carried at that film is about " + format_number(std::round(res.capacity_n)) + " N";
  }
  if (!counts.converged) {
    res.converged = false;
    if (res.message.empty()) res.message = "cavitation active-set iteration did not converge";
  }
  const bool thd_update = thd_step != nullptr && thd_step->update && thd_step->thd != nullptr;
  const bool heat_flows = thd_step != nullptr && thd_step->flows != nullptr;
  if (!res.converged || (!coefficients && !thd_update && !heat_flows)) {
    res.active_set_iterations = counts.active_set_iterations;
    res.factorizations = counts.factorizations;
    return res;
  }

  // Unloaded pads: placed at the edge of their p = 0 plateau (place_unloaded, above).
  if (coupled == nullptr) place_unloaded(z);

  if (thd_step != nullptr && end_z != nullptr) *end_z = z;  // with the unloaded pads placed
  if (thd_update) {  // the energy equations at this equilibrium give the next field
    std::vector<const detail::JournalFilm*> films;
    for (int k = 0; k < pads.size(); ++k) films.push_back(pads.pad(k).film.get());
    thd_step->change = thd_step->thd->update(films);
  }
  if (heat_flows) *thd_step->flows = state_flows();  // effective_temperature: the balance's input at this state
  if (!coefficients) {
    res.active_set_iterations = counts.active_set_iterations;
    res.factorizations = counts.factorizations;
    return res;
  }

  // Pad states and coefficients.
  TiltingPadSolution sol;
  sol.pad_clearance_m = cp;
  sol.whirl_ratio = options.whirl_ratio;
  Eigen::MatrixXd kbar = Eigen::MatrixXd::Zero(nd, nd), cbar = Eigen::MatrixXd::Zero(nd, nd);
  const double p_scale = f0 / (radius * radius);
  const double power_scale = mu * omega * omega * std::pow(radius, 4) / cp;
  const double flow_scale = omega * radius * radius * cp / 12.0;
  const double r_pivot = radius + cp + g.pad_thickness_m;
  sol.dof_names = {"journal_y", "journal_z"};
  for (int k = 0; k < pads.size(); ++k) {
    Pad& p = pads.pad(k);
    const Eigen::Vector2d q = pads.q_of(k, z);
    TiltingPadState s;
    s.pivot_deg = g.first_pivot_deg + 360.0 * k / g.pads;
    s.tilt_displacement_m = z[pads.eta_index(k)] * cp;
    s.tilt_rad = -s.tilt_displacement_m / r_pivot;
    if (pads.radial()) s.pivot_deflection_m = z[pads.u_index(k)] * cp;
    s.load_n = p.force.norm() * f0;
    s.radial_load_n = -p.n.dot(p.force) * f0;
    s.tangential_load_n = -p.t.dot(p.force) * f0;
    s.min_film_thickness_m = p.film->min_film(q) * cp;
    s.max_pressure_pa = p.film->max_pressure() * p_scale;
    s.friction_power_w = p.film->friction_integral(q) * power_scale;
    res.max_pressure_pa = std::max(res.max_pressure_pa, s.max_pressure_pa);
    res.friction_power_w += s.friction_power_w;
    // Performance as for a fixed-geometry land (film_performance.hpp): each pad is one land, its
    // trailing-edge flow is the hot oil carried over to the next pad.
    const detail::JournalFilmPerformance fp = p.film->performance();
    s.power_loss_w = fp.power * power_scale;
    res.power_loss_w += s.power_loss_w;
    res.dissipation_w += fp.dissipation * power_scale;
    res.inlet_flow_m3_per_s += fp.inlet_flow * flow_scale;
    res.side_leakage_m3_per_s += fp.side_leakage * flow_scale;
    res.groove_outflow_m3_per_s += fp.trailing_flow * flow_scale;
    res.min_film_thickness_m = k == 0 ? s.min_film_thickness_m : std::min(res.min_film_thickness_m, s.min_film_thickness_m);
    sol.pads.push_back(s);
    sol.dof_names.push_back("pad" + std::to_string(k) + "_eta");
    if (pads.radial()) sol.dof_names.push_back("pad" + std::to_string(k) + "_pivot");

    Eigen::Matrix2d d_dq, d_dv;
    detail::film_force_derivatives(*p.film, q, options.linearized_coefficients, options.place_free_boundary,
                                   options.perturbation, d_dq, d_dv, counts);
    pads.scatter(k, -d_dq, kbar);
    pads.scatter(k, -d_dv, cbar);
    if (pads.radial()) kbar(pads.u_index(k), pads.u_index(k)) += kappa;
  }
  if (!counts.converged) {
    res.converged = false;
    res.message = "cavitation active-set iteration did not converge in the coefficient perturbations";
  }
  sol.stiffness = kbar * (f0 / cp);
  sol.damping = cbar * (f0 / (cp * omega));
  sol.mass = Eigen::MatrixXd::Zero(nd, nd);
  for (int k = 0; k < pads.size(); ++k) {
    sol.mass(pads.eta_index(k), pads.eta_index(k)) = g.pad_pitch_inertia_kg_m2 / (r_pivot * r_pivot);
    if (pads.radial()) sol.mass(pads.u_index(k), pads.u_index(k)) = g.pad_mass_kg;
  }
  reduce_pad_coefficients(sol.stiffness, sol.damping, sol.mass, options.whirl_ratio * omega, res.stiffness_n_per_m,
                          res.damping_ns_per_m);
  Eigen::Matrix2d rot;
  rot << std::cos(alpha), -std::sin(alpha), std::sin(alpha), std::cos(alpha);
  res.stiffness_load_frame = rot.transpose() * res.stiffness_n_per_m * rot;
  res.damping_load_frame = rot.transpose() * res.damping_ns_per_m * rot;
  res.K_bar = res.stiffness_load_frame * cb / point.load_n;
  res.B_bar = res.damping_load_frame * cb * omega / point.load_n;
  res.friction_torque_n_m = res.power_loss_w / omega;
  res.friction_coefficient = res.friction_torque_n_m / (radius * point.load_n);
  // The film's viscosity (isothermal; thd and effective_temperature overwrite the thermal fields).
  res.viscosity_pa_s = mu;
  res.thermal_iterations = 1;
  if (coupled != nullptr)
    res.sommerfeld_number = mu * (point.speed_rpm / 60.0) * bearing.length_m * bearing.diameter_m / point.load_n *
                            std::pow(radius / cb, 2);
  const double t_supply =
      bearing.thermal.has_oil ? bearing.thermal.supply_temperature_c : std::numeric_limits<double>::quiet_NaN();
  res.supply_temperature_c = res.inlet_temperature_c = res.effective_temperature_c = res.outlet_temperature_c =
      res.max_temperature_c = t_supply;
  res.active_set_iterations = counts.active_set_iterations;
  res.factorizations = counts.factorizations;
  res.tilting_pad = std::move(sol);
  return res;
}

}  // namespace

JournalResult solve_tilting_pad_journal(const JournalBearing& bearing, const JournalOperatingPoint& point,
                                        const JournalOptions& options, const JournalWarmStart* warm_start) {
  if (bearing.thermal.model == ThermalModel::thd) return detail::solve_tilting_pad_thd(bearing, point, options, warm_start);
  if (bearing.thermal.model == ThermalModel::effective_temperature)
    return detail::solve_tilting_pad_effective_temperature(bearing, point, options, warm_start);
  return solve_impl(bearing, point, options, warm_start, nullptr, nullptr);
}

JournalResult detail::tilting_pad_equilibrium(const JournalBearing& bearing, const JournalOperatingPoint& point,
                                              const JournalOptions& options, const JournalWarmStart* warm_start,
                                              bool coefficients, TiltingPadThdStep& step) {
  return solve_impl(bearing, point, options, warm_start, nullptr, nullptr, true, step.end_z, coefficients, &step);
}

JournalFilmState tilting_pad_film(const JournalBearing& bearing, double speed_rpm, double y_m, double z_m,
                                  const JournalOptions& options) {
  check_range("y_m", y_m, Range::any());
  check_range("z_m", z_m, Range::any());
  const Eigen::Vector2d q(y_m / pad_clearance(bearing), z_m / pad_clearance(bearing));
  JournalFilmState s;
  solve_impl(bearing, {speed_rpm, 1.0, 0.0}, options, nullptr, &q, &s);
  return s;
}

}  // namespace bullgear::bearing_fd
