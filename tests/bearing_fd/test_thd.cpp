// The thd thermal model of journal bearings (film-averaged temperature field, viscosity field in
// the Reynolds equation, outer Picard loop; docs/thermal.md): energy balance, isothermal limit,
// viscosity-field scaling of the film, grid convergence of T_max, comparison with the
// effective-temperature heat balance.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "bearing_fd/journal.hpp"
#include "bearing_fd/journal_film.hpp"
#include "common/json_reader.hpp"

using namespace bullgear;
using namespace bullgear::bearing_fd;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
double rel(const Eigen::Matrix2d& a, const Eigen::Matrix2d& b) { return (a - b).norm() / b.norm(); }

Json pinion_json() {
  return read_json_file(std::string(BULLGEAR_SOURCE_DIR) + "/cases/bearings/igc_pinion_journal.json");
}

Json with_oil(Json j, const std::string& model, double carry_over) {
  j.erase("viscosity_pa_s");
  j["oil"] = "ISO VG32";
  j["supply_temperature_c"] = 40.0;
  j["thermal"] = {{"model", model}, {"hot_oil_carry_over", carry_over}};
  return j;
}

Json grooved(Json j) {
  j["geometry"] = "axial_grooves";
  j["lands"] = Json::array({Json{{"center_deg", 0}, {"arc_deg", 160}}, Json{{"center_deg", 180}, {"arc_deg", 160}}});
  return j;
}

JournalBearing bearing_of(const Json& j) { return journal_bearing_from_json(j, "test"); }

}  // namespace

TEST_CASE("thd: adiabatic energy balance, heat convected out = power loss") {
  struct Case {
    const char* what;
    JournalBearing b;
    JournalOperatingPoint p;
  } cases[] = {
      {"plain pinion journal, 12000 rpm, 2500 N at 30 deg", bearing_of(with_oil(pinion_json(), "thd", 0.0)),
       {12000.0, 2500.0, 0.5236}},
      {"two axial grooves, carry-over 0.6", bearing_of(with_oil(grooved(pinion_json()), "thd", 0.6)),
       {30000.0, 1500.0, 0.0}},
  };
  for (const Case& c : cases) {
    const std::string what = c.what;
    CAPTURE(what);
    const JournalResult r = solve_journal(c.b, c.p);
    INFO(r.message);
    REQUIRE(r.converged);
    MESSAGE(c.what << ": P = " << r.power_loss_w << " W, heat carried = " << r.heat_carried_w << " W, T_in "
                   << r.inlet_temperature_c << ", T_mean " << r.effective_temperature_c << ", T_out "
                   << r.outlet_temperature_c << ", T_max " << r.max_temperature_c << " degC at "
                   << r.max_temperature_theta_deg << " deg, z = " << r.max_temperature_axial_m << " m, land "
                   << r.max_temperature_land << "; " << r.thd_picard_iterations << " Picard iterations, "
                   << r.thermal_iterations << " film solves");
    // The sum of the cell balances telescopes to heat out - heat in = sum of the cells' dissipation,
    // and that equals the shear power on the journal (summation by parts on the Reynolds solution):
    // both to round-off. 1e-9 leaves room for the complementarity residual and the Picard tolerance
    // (the power is the film's at the field of the last iteration, the heat at the next).
    CHECK(rel(r.heat_carried_w, r.power_loss_w) < 1e-9);
    CHECK(rel(r.dissipation_w, r.power_loss_w) < 1e-9);
    CHECK(r.force_residual < 1e-9);
    // Adiabatic, heated only: no oil is colder than the inlet, the hottest is hotter than the mix.
    CHECK(r.inlet_temperature_c >= 40.0);
    CHECK(r.outlet_temperature_c > r.inlet_temperature_c);
    CHECK(r.max_temperature_c > r.outlet_temperature_c);
    CHECK(r.max_temperature_c > r.effective_temperature_c);
  }
}
