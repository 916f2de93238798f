// The thd model's temperature field between Picard iterations (journal_thd.hpp).
#include "bearing_fd/journal_thd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bullgear::bearing_fd::detail {

JournalThd::JournalThd(const ThermalSpec& thermal, double reference_viscosity_pa_s, double omega, double radius_m,
                       double clearance_m, bool grooved)
    : th_(thermal),
      mu_ref_(reference_viscosity_pa_s),
      omega_(omega),
      radius_(radius_m),
      clearance_(clearance_m),
      grooved_(grooved),
      inlet_c_(thermal.supply_temperature_c),
      property_c_(thermal.supply_temperature_c),
      journal_c_(thermal.supply_temperature_c) {}

void JournalThd::apply(JournalFilm& film) {
  const auto viscosity_ratio = [&](double c) {
    return th_.oil.dynamic_viscosity_pa_s(std::clamp(c, kOilMinTemperatureC, kOilMaxTemperatureC)) / mu_ref_;
  };
  if (th_.across_film_points > 0) {  // a band field (supply temperature everywhere at first)
    if (bands_.empty())
      for (int k = 0; k < film.land_count(); ++k) {
        const auto nodes = static_cast<Eigen::Index>(film.land_nodes_circumferential(k)) * film.half_axial_nodes();
        bands_.push_back(Eigen::MatrixXd::Constant(nodes, th_.across_film_points, th_.supply_temperature_c));
        temperature_.push_back(Eigen::VectorXd::Constant(nodes, th_.supply_temperature_c));
      }
    std::vector<Eigen::MatrixXd> ratio;
    for (const Eigen::MatrixXd& t : bands_) ratio.push_back(t.unaryExpr(viscosity_ratio));
    film.set_film_profile(std::move(ratio), pressurised_);
    return;
  }
  if (temperature_.empty())
    for (int k = 0; k < film.land_count(); ++k)
      temperature_.push_back(Eigen::VectorXd::Constant(
          static_cast<Eigen::Index>(film.land_nodes_circumferential(k)) * film.half_axial_nodes(), th_.supply_temperature_c));
  std::vector<Eigen::VectorXd> ratio;
  for (const Eigen::VectorXd& t : temperature_)
    // An iterate beyond the oil model's range is held at its edge (the converged field is checked
    // by the caller: overheated() after the loop).
    ratio.push_back(t.unaryExpr([&](double c) {
      return th_.oil.dynamic_viscosity_pa_s(std::clamp(c, kOilMinTemperatureC, kOilMaxTemperatureC)) / mu_ref_;
    }));
  film.set_viscosity_field(std::move(ratio), pressurised_);
}

bool JournalThd::overheated(std::string& message, bool recent) const {
  const double t = recent ? std::max(summary_.max_temperature_c, previous_max_c_) : summary_.max_temperature_c;
  if (t <= kOilMaxTemperatureC) return false;
  message = "thd: film temperature " + format_number(t) + " degC above " +
            format_number(kOilMaxTemperatureC) + " degC (beyond the oil model): the bearing overheats at this point";
  return true;
}

double JournalThd::update(const JournalFilm& film) {
  const double rho_cp = th_.heat_capacity_scale * th_.oil.density_kg_m3(property_c_) *
                        th_.oil.specific_heat_j_per_kg_k(property_c_);
  const double theta = 12.0 * mu_ref_ * omega_ * radius_ * radius_ / (rho_cp * clearance_ * clearance_);
  if (th_.across_film_points > 0) return update_across_film(film, rho_cp, theta);
  const std::vector<ThdEnergyResult> e = film.energy(inlet_c_, theta);
  const double power_scale = mu_ref_ * omega_ * omega_ * std::pow(radius_, 4) / clearance_;
  const double flow_scale = omega_ * radius_ * radius_ * clearance_ / 12.0;

  JournalThdSummary s;
  s.inlet_temperature_c = inlet_c_;
  s.picard_iterations = summary_.picard_iterations + 1;
  s.max_temperature_c = -1e300;
  double change = 0.0, area = 0.0, area_t = 0.0, heat_out = 0.0, heat_in = 0.0, outflow = 0.0, diss = 0.0;
  double trailing = 0.0, trailing_heat = 0.0, leading = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const Eigen::VectorXd& t = e[k].temperature;
    const int n = film.land_nodes_circumferential(static_cast<int>(k));
    change = std::max(change, (t - temperature_[k]).cwiseAbs().maxCoeff());
    area += film.land_dtheta(static_cast<int>(k)) * static_cast<double>(t.size());
    area_t += film.land_dtheta(static_cast<int>(k)) * t.sum();
    for (Eigen::Index m = 0; m < t.size(); ++m)
      if (t[m] > s.max_temperature_c) {  // first hottest node in land, then node order: deterministic
        s.max_temperature_c = t[m];
        s.max_land = static_cast<int>(k);
        s.max_theta_rad = film.node_theta(static_cast<int>(k), static_cast<int>(m % n));
        s.max_zeta = film.node_zeta(static_cast<int>(m / n));
      }
    heat_out += e[k].heat_out;
    heat_in += e[k].heat_in;
    outflow += e[k].outflow;
    diss += e[k].dissipation;
    trailing += e[k].trailing_outflow;
    trailing_heat += e[k].trailing_heat;
    leading += e[k].leading_inflow;
  }
  s.mean_temperature_c = area_t / area;
  s.outlet_temperature_c = outflow > 0.0 ? heat_out / outflow : inlet_c_;
  s.heat_carried_w = 2.0 * rho_cp * flow_scale * (heat_out - heat_in);  // both halves
  s.dissipation_w = 2.0 * power_scale * diss;
  s.max_theta_rad = std::fmod(s.max_theta_rad, 2.0 * std::numbers::pi);
  if (s.max_theta_rad < 0.0) s.max_theta_rad += 2.0 * std::numbers::pi;
  previous_max_c_ = summary_.max_temperature_c;
  summary_ = s;
  if (!std::isfinite(s.max_temperature_c)) {
    message_ = "thd: the energy equation gave a non-finite temperature";
    return std::numeric_limits<double>::quiet_NaN();
  }
  pressurised_.clear();
  for (std::size_t k = 0; k < e.size(); ++k) {
    temperature_[k] = e[k].temperature;
    pressurised_.push_back(film.land_pressure(static_cast<int>(k)).unaryExpr([](double v) { return v > 0.0 ? 1.0 : 0.0; }));
  }
  // Carry-over at the grooves (thermal.hpp): T_in = T_s + lambda r (T_trailing - T_s), r = Q_tr / Q_in <= 1.
  double inlet = th_.supply_temperature_c;
  if (grooved_ && trailing > 0.0 && leading > 0.0) {
    const double r = std::clamp(trailing / leading, 0.0, 1.0);
    inlet += th_.hot_oil_carry_over * r * (trailing_heat / trailing - th_.supply_temperature_c);
  }
  change = std::max(change, std::abs(inlet - inlet_c_));
  inlet_c_ = inlet;
  change = std::max(change, std::abs(s.mean_temperature_c - property_c_));
  property_c_ = std::clamp(s.mean_temperature_c, kOilMinTemperatureC, kOilMaxTemperatureC);
  return change;
}

// Across the film: the same summary from the band fields; the journal at the temperature that makes
// the net heat into it zero (the classic assumption: over a revolution the journal gives back what
// it takes; its own conduction keeps its surface at one temperature).
double JournalThd::update_across_film(const JournalFilm& film, double rho_cp, double theta) {
  const double conductivity = th_.oil.thermal_conductivity_w_per_m_k(property_c_);
  const double conduction = 12.0 * conductivity / (rho_cp * omega_ * clearance_ * clearance_);
  // The journal's temperature exactly for this film and inlet: the energy equation is linear in
  // T_J, so the net heat into the journal is affine in it; two solves give the line, the third the
  // field at its zero (no net heat into the journal).
  const double journal_before = journal_c_;
  const std::vector<AcrossFilmEnergy> systems = film.energy_across_film_systems(theta, conduction);
  const auto net_heat = [&](double tj) {
    double q = 0.0;
    for (const AcrossFilmEnergy& a : systems) q += a.solve(inlet_c_, tj).journal_heat_in;
    return q;
  };
  const double q0 = net_heat(journal_c_), q1 = net_heat(journal_c_ + 1.0);
  if (std::isfinite(q0) && std::isfinite(q1) && q0 != q1) journal_c_ -= q0 / (q1 - q0);
  std::vector<AcrossFilmEnergyResult> e;
  for (const AcrossFilmEnergy& a : systems) e.push_back(a.solve(inlet_c_, journal_c_));
  const double power_scale = mu_ref_ * omega_ * omega_ * std::pow(radius_, 4) / clearance_;
  const double flow_scale = omega_ * radius_ * radius_ * clearance_ / 12.0;
  JournalThdSummary s;
  s.inlet_temperature_c = inlet_c_;
  s.picard_iterations = summary_.picard_iterations + 1;
  s.max_temperature_c = s.max_bush_temperature_c = -1e300;
  s.across_film_points = th_.across_film_points;
  s.journal_temperature_c = journal_c_;
  double change = 0.0, area = 0.0, area_t = 0.0, heat_out = 0.0, heat_in = 0.0, outflow = 0.0, diss = 0.0;
  double trailing = 0.0, trailing_heat = 0.0, leading = 0.0, journal_in = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const Eigen::MatrixXd& t = e[k].temperature;
    const int n = film.land_nodes_circumferential(static_cast<int>(k));
    change = std::max(change, (t - bands_[k]).cwiseAbs().maxCoeff());
    area += film.land_dtheta(static_cast<int>(k)) * static_cast<double>(t.rows());
    area_t += film.land_dtheta(static_cast<int>(k)) * e[k].mean_temperature.sum();
    for (Eigen::Index m = 0; m < t.rows(); ++m) {  // first hottest node in land, then node order
      const double hottest = t.row(m).maxCoeff();
      if (hottest > s.max_temperature_c) {
        s.max_temperature_c = hottest;
        s.max_land = static_cast<int>(k);
        s.max_theta_rad = film.node_theta(static_cast<int>(k), static_cast<int>(m % n));
        s.max_zeta = film.node_zeta(static_cast<int>(m / n));
      }
      if (e[k].wall_temperature[m] > s.max_bush_temperature_c) {
        s.max_bush_temperature_c = e[k].wall_temperature[m];
        s.max_bush_land = static_cast<int>(k);
        s.max_bush_theta_rad = film.node_theta(static_cast<int>(k), static_cast<int>(m % n));
        s.max_bush_zeta = film.node_zeta(static_cast<int>(m / n));
      }
    }
    heat_out += e[k].audit.heat_out;
    heat_in += e[k].audit.heat_in;
    outflow += e[k].audit.outflow;
    diss += e[k].audit.dissipation;
    trailing += e[k].audit.trailing_outflow;
    trailing_heat += e[k].audit.trailing_heat;
    leading += e[k].audit.leading_inflow;
    journal_in += e[k].journal_heat_in;
  }
  s.mean_temperature_c = area_t / area;
  s.outlet_temperature_c = outflow > 0.0 ? heat_out / outflow : inlet_c_;
  // Convected out - in; the conducted journal heat (zero at convergence) is reported apart.
  s.heat_carried_w = 2.0 * rho_cp * flow_scale * (heat_out - heat_in);
  s.journal_heat_w = 2.0 * rho_cp * flow_scale * journal_in;
  s.dissipation_w = 2.0 * power_scale * diss;
  for (double* a : {&s.max_theta_rad, &s.max_bush_theta_rad}) {
    *a = std::fmod(*a, 2.0 * std::numbers::pi);
    if (*a < 0.0) *a += 2.0 * std::numbers::pi;
  }
  previous_max_c_ = summary_.max_temperature_c;
  summary_ = s;
  if (!std::isfinite(s.max_temperature_c) || !std::isfinite(s.max_bush_temperature_c)) {
    message_ = "thd: the energy equation gave a non-finite temperature";
    return std::numeric_limits<double>::quiet_NaN();
  }
  pressurised_.clear();
  for (std::size_t k = 0; k < e.size(); ++k) {
    bands_[k] = e[k].temperature;
    temperature_[k] = e[k].mean_temperature;
    pressurised_.push_back(film.land_pressure(static_cast<int>(k)).unaryExpr([](double v) { return v > 0.0 ? 1.0 : 0.0; }));
  }
  double inlet = th_.supply_temperature_c;
  if (grooved_ && trailing > 0.0 && leading > 0.0) {
    const double r = std::clamp(trailing / leading, 0.0, 1.0);
    inlet += th_.hot_oil_carry_over * r * (trailing_heat / trailing - th_.supply_temperature_c);
  }
  change = std::max(change, std::abs(inlet - inlet_c_));
  inlet_c_ = inlet;
  change = std::max(change, std::abs(journal_c_ - journal_before));
  change = std::max(change, std::abs(s.mean_temperature_c - property_c_));
  property_c_ = std::clamp(s.mean_temperature_c, kOilMinTemperatureC, kOilMaxTemperatureC);
  return change;
}

}  // namespace bullgear::bearing_fd::detail
