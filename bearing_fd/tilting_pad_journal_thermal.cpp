// The effective_temperature model of a tilting-pad journal (tilting_pad_thd.hpp, docs/thermal.md): the
// classic heat balance of thermal.hpp applied to the bearing as a whole, one viscosity for every pad.
//
// At a fixed state z (journal position and pad tilts, C_p units) the nondimensional pad films do not
// depend on the viscosity: the flows are fixed and the power loss is proportional to mu, so the heat
// balance of that state, T = T_eff(mu(T)), is a scalar equation solved without any film solve
// (fixed_film_effective_temperature).
//
// Coupled solve (the default path): ONE pad equilibrium in which every evaluation of the state is
// followed by that state's balance, which sets the viscosity and so the load parameter
// W / (mu omega R^4 / C_p^2) the next Newton step aims at (tilting_pad_journal.cpp, as the
// fixed-geometry journal's coupled equilibrium; the coarse-grid predictor is coupled too; the
// unloaded pads are kept at their plateau edge, since their flows and power enter the balance).
// Converged: force residual below the options' tolerance with the balance exact (1e-10 degC) at the
// final state, so mu = mu(T_eff) of the reported balance; then the coefficients and the pad
// reduction at that viscosity, the temperature frozen in the perturbation.
//
// Nested solve (fallback when the coupled one fails: capacity, a failing balance, more Newton states
// than max_iterations): the map G(T) = (the balance at the equilibrium of mu(T)) has a small slope,
// and its fixed point T = G(T) is found by the secant method, each
// evaluation a pad equilibrium warm-started from the previous state (the first one at the supply
// viscosity is the isothermal equilibrium, with its coarse-grid predictor). While the balance is
// more than 0.01 K from its fixed point the equilibria stop at a force residual of 1e-6 of the load
// (it moves T by far less than that), then at the options' tolerance. Converged when the
// balance evaluated once at the equilibrium of mu(T) (the reported temperatures) returns T to within
// temperature_tolerance_c. Then the coefficients and the pad reduction at that viscosity, with the
// temperature frozen in the perturbation (the viscosity follows neither the journal nor the pads).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "bearing_fd/tilting_pad_journal.hpp"
#include "bearing_fd/tilting_pad_thd.hpp"

namespace bullgear::bearing_fd::detail {

namespace {

// The reported balance from the reported power and flows (exactly those of the result) at the
// film's temperature t.
void report_balance(const ThermalSpec& th, double t, JournalResult& r) {
  FilmHeatInput in;
  in.power_w = r.power_loss_w;
  in.inlet_flow_m3_per_s = r.inlet_flow_m3_per_s;
  in.side_leakage_m3_per_s = r.side_leakage_m3_per_s;
  in.trailing_flow_m3_per_s = r.groove_outflow_m3_per_s;
  in.has_trailing_edge = true;
  const HeatBalance hb = heat_balance(th, in, t);
  r.supply_temperature_c = th.supply_temperature_c;
  r.inlet_temperature_c = hb.inlet_temperature_c;
  r.effective_temperature_c = hb.effective_temperature_c;
  r.outlet_temperature_c = r.max_temperature_c = hb.outlet_temperature_c;  // as the fixed-geometry model
}

// The nested iteration: the secant loop on G(T) above, each evaluation a pad equilibrium.
JournalResult solve_nested(const JournalBearing& bearing, const JournalOperatingPoint& point,
                           const JournalOptions& options, const JournalWarmStart* warm_start) {
  const ThermalSpec& th = bearing.thermal;
  JournalBearing b = bearing;  // b.viscosity_pa_s: the film's viscosity of the current equilibrium
  Eigen::VectorXd z, z_new;
  TiltingPadHeatFlows flows;
  JournalResult r;
  int equilibria = 0, newton = 0, active = 0, factorizations = 0;
  JournalOptions loose = options;  // the equilibria far from the fixed point need not be tight
  loose.force_tolerance = std::max(options.force_tolerance, 1e-6);
  bool far = true;
  auto equilibrium = [&](double temperature_c, bool coefficients) {
    b.viscosity_pa_s = th.oil.dynamic_viscosity_pa_s(temperature_c);
    const JournalOptions& o = far && !coefficients ? loose : options;
    TiltingPadThdStep step;
    step.start_z = z.size() > 0 ? &z : nullptr;
    step.end_z = &z_new;
    step.flows = &flows;
    r = tilting_pad_equilibrium(b, point, o, warm_start, coefficients, step);
    ++equilibria;
    newton += r.equilibrium_iterations;
    active += r.active_set_iterations;
    factorizations += r.factorizations;
    if (r.converged) z = z_new;
    return r.converged;
  };
  auto heat_input = [&]() {
    FilmHeatInput in;
    in.inlet_flow_m3_per_s = flows.inlet_flow_m3_per_s;
    in.side_leakage_m3_per_s = flows.side_leakage_m3_per_s;
    in.trailing_flow_m3_per_s = flows.trailing_flow_m3_per_s;
    in.has_trailing_edge = true;  // every pad has one
    return in;
  };

  // Secant on F(T) = G(T) - T from T_supply; a step the secant cannot give (flat F, or a step that
  // leaves [T_supply, the oil model's edge]) is the plain fixed-point step T <- G(T).
  double t = th.supply_temperature_c, t_prev = 0.0, f_prev = 0.0;
  bool converged = false, have_prev = false;
  std::string failure;
  HeatBalance last;  // the balance at the last converged equilibrium (reported if the loop fails)
  bool have_last = false;
  for (;;) {
    if (!equilibrium(t, false)) break;
    // The balance evaluated once at this equilibrium (what is reported): P at mu(t), rho c_p at t.
    FilmHeatInput once = heat_input();
    once.power_w = flows.power_w_per_pa_s * b.viscosity_pa_s;
    last = heat_balance(th, once, t);
    have_last = true;
    if (!far && std::abs(last.effective_temperature_c - t) < th.temperature_tolerance_c) {
      converged = true;
      break;
    }
    const EffectiveTemperatureResult g = fixed_film_effective_temperature(th, flows.power_w_per_pa_s, heat_input());
    if (!g.converged) {
      failure = g.message;
      break;
    }
    if (equilibria >= th.max_iterations) {
      failure = "effective temperature did not converge in " + std::to_string(equilibria) +
                " pad equilibria (last change " + format_number(std::abs(g.temperature_c - t)) + " degC)";
      break;
    }
    const double f = g.temperature_c - t;
    if (std::abs(f) < 1e-2) far = false;  // close: from the next one on the equilibria are tight
    double next = g.temperature_c;
    if (have_prev && f != f_prev) {
      const double secant = t - f * (t - t_prev) / (f - f_prev);
      if (std::isfinite(secant) && secant >= th.supply_temperature_c && secant <= kOilMaxTemperatureC) next = secant;
    }
    t_prev = t;
    f_prev = f;
    have_prev = true;
    t = next;
  }
  if (converged) equilibrium(t, true);  // from the converged state: no Newton step, the coefficients

  r.equilibrium_iterations = newton;
  r.active_set_iterations = active;
  r.factorizations = factorizations;
  r.thermal_iterations = equilibria;
  r.supply_temperature_c = th.supply_temperature_c;
  if (!failure.empty() && r.converged) {
    r.converged = false;
    r.message = failure;
  }
  r.viscosity_pa_s = b.viscosity_pa_s;  // mu(t)
  if (!converged || !r.converged) {
    // Not converged: the balance of the last equilibrium found, else (e.g. the load exceeds the
    // capacity at the supply viscosity) the supply temperature.
    if (have_last) {
      r.inlet_temperature_c = last.inlet_temperature_c;
      r.effective_temperature_c = last.effective_temperature_c;
      r.outlet_temperature_c = r.max_temperature_c = last.outlet_temperature_c;
    } else {
      r.inlet_temperature_c = r.effective_temperature_c = r.outlet_temperature_c = r.max_temperature_c =
          th.supply_temperature_c;
    }
    return r;
  }
  report_balance(th, t, r);
  return r;  // film viscosity mu(t), |t - effective_temperature_c| < temperature_tolerance_c
}

}  // namespace

JournalResult solve_tilting_pad_effective_temperature(const JournalBearing& bearing, const JournalOperatingPoint& point,
                                                      const JournalOptions& options,
                                                      const JournalWarmStart* warm_start) {
  const ThermalSpec& th = bearing.thermal;
  // Coupled: one equilibrium (with its coupled coarse-grid predictor) in which every evaluation of the
  // state is followed by that state's balance (tilting_pad_journal.cpp); the coefficients at its end.
  JournalBearing b = bearing;
  b.viscosity_pa_s = th.oil.dynamic_viscosity_pa_s(th.supply_temperature_c);  // until the first balance
  TiltingPadThdStep step;
  step.coupled = &th;
  JournalResult r = tilting_pad_equilibrium(b, point, options, warm_start, true, step);
  if (r.converged && step.heat_message.empty() && step.coupled_newton + 1 <= th.max_iterations) {
    r.thermal_iterations = step.coupled_newton + 1;
    report_balance(th, step.temperature_c, r);
    return r;  // film viscosity mu(t), t = the balance of the final state to 1e-10 degC
  }
  // Anything else (the load exceeds the capacity, a balance that fails, too many iterations): the
  // nested iteration decides and reports, as before the coupled solve existed.
  return solve_nested(bearing, point, options, warm_start);
}

}  // namespace bullgear::bearing_fd::detail
