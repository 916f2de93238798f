// The equilibrium loops of solve_thrust evaluate the pad without its damping solves and add the
// damping once, at the accepted state, on that evaluation's factorisation (PadModel::add_damping):
// the damping reported must be the converged film's, i.e. that of an independent pad solve at the
// reported position (solve_thrust_pad, which computes K and C in one evaluation), for both kinds of
// pad and both pivots, whichever evaluation the Newton iteration and its line search ended on.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "bearing_fd/thrust.hpp"
#include "common/json_reader.hpp"
#include "common/units.hpp"

namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tests/CMakeLists.txt)

using namespace bullgear;
using namespace bullgear::bearing_fd;

namespace {

ThrustBearing load_case(const std::string& name) {
  return thrust_bearing_from_json(read_json_file(std::string(BULLGEAR_SOURCE_DIR) + "/cases/bearings/" + name + ".json"),
                                  name);
}
double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

void check_state(const ThrustBearing& b, double rpm, double load) {
  CAPTURE(b.name);
  CAPTURE(rpm);
  CAPTURE(load);
  const ThrustResult r = solve_thrust(b, rpm, load);
  INFO(r.message);
  REQUIRE(r.converged);
  const ThrustPadFilm f = solve_thrust_pad(b, rpm, {r.film_thickness_pivot_m, r.pitch_rad, r.roll_rad});
  REQUIRE(f.converged);
  // The pad solve is cold and at the final film; the equilibrium's is at its reference film, rescaled
  // (exact in h): equal to round-off.
  CHECK(rel(r.frozen_tilt_damping_ns_per_m, b.pads * f.damping(0, 0)) < 1e-9);
  CHECK(rel(r.frozen_tilt_stiffness_n_per_m, b.pads * f.stiffness(0, 0)) < 1e-9);
  const int pad_dofs = b.kind == ThrustKind::taper_land ? 0 : (b.pivot_type == PivotType::point ? 2 : 1);
  const ReducedCoefficients dyn =
      reduce_over_pad_dofs(f.stiffness, f.damping, ThrustOptions{}.whirl_ratio * rpm_to_rad_s(rpm), pad_dofs);
  CHECK(rel(r.damping_ns_per_m, b.pads * dyn.damping) < 1e-8);
  CHECK(rel(r.stiffness_n_per_m, b.pads * dyn.stiffness) < 1e-8);
  CHECK(r.damping_ns_per_m > 0.0);
}

}  // namespace

TEST_CASE("thrust: the damping added at the accepted state is the converged film's") {
  for (const char* name : {"igc_bull_thrust", "igc_input_thrust", "igc_pinion_thrust"})
    for (auto [rpm, load] : {std::pair{3000.0, 1000.0}, std::pair{12000.0, 200.0}, std::pair{1500.0, 20000.0}})
      check_state(load_case(name), rpm, load);
  ThrustBearing line = load_case("igc_bull_thrust");
  line.pivot_type = PivotType::line;
  check_state(line, 3000.0, 1200.0);
}

}}  // namespace BULLGEAR_UNITY_ID
