// Journal bearing: the CHOLMOD film-block option (JournalOptions::factorization) gives UMFPACK's
// complete point (equilibrium, coefficients, performance) to round-off, for the plain and the
// grooved (Lund & Thomsen) bearing, Reynolds cavitation and half-Sommerfeld (the uncut ring).
#include <doctest/doctest.h>

#include <cmath>

#include "journal_test_support.hpp"

namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tests/CMakeLists.txt)

using namespace journal_test;

TEST_CASE("journal: CHOLMOD and UMFPACK give the same point to round-off") {
  for (bool grooved : {false, true})
    for (double s : {1.0, 0.2, 0.05}) {
      CAPTURE(grooved);
      CAPTURE(s);
      const JournalBearing b = grooved ? lund_bearing() : bearing_with(0.5, Cavitation::reynolds);
      const JournalOperatingPoint op{kSpeedRpm, load_for_sommerfeld(b, s), 0.3};
      JournalOptions chol;
      chol.factorization = FvFactorization::cholmod;
      const JournalResult a = solve_journal(b, op), c = solve_journal(b, op, chol);
      REQUIRE(a.converged);
      REQUIRE(c.converged);
      // Newton stops at |F + W| / W < 1e-9, so two round-off-different paths may stop one
      // iteration apart: positions agree to that tolerance (times the condition of K), the
      // coefficients to a few times it.
      CHECK(std::abs(c.eccentricity_ratio - a.eccentricity_ratio) < 1e-8);
      CHECK(std::abs(c.attitude_angle_rad - a.attitude_angle_rad) < 1e-8);
      CHECK((c.K_bar - a.K_bar).cwiseAbs().maxCoeff() < 1e-7 * a.K_bar.cwiseAbs().maxCoeff());
      CHECK((c.B_bar - a.B_bar).cwiseAbs().maxCoeff() < 1e-7 * a.B_bar.cwiseAbs().maxCoeff());
      CHECK(std::abs(c.power_loss_w - a.power_loss_w) < 1e-8 * a.power_loss_w);
      CHECK(std::abs(c.side_leakage_m3_per_s - a.side_leakage_m3_per_s) < 1e-8 * a.side_leakage_m3_per_s);
      CHECK(c.factorizations == a.factorizations);  // the same active sets along the same path
    }
  // Half-Sommerfeld: the full-film solve factorises the whole periodic ring (not cut by a cavitated zone).
  const JournalBearing full = bearing_with(0.5, Cavitation::half_sommerfeld);
  const JournalOperatingPoint op{kSpeedRpm, load_for_sommerfeld(full, 0.5), 0.0};
  JournalOptions chol;
  chol.factorization = FvFactorization::cholmod;
  const JournalResult a = solve_journal(full, op), c = solve_journal(full, op, chol);
  REQUIRE(a.converged);
  REQUIRE(c.converged);
  CHECK((c.K_bar - a.K_bar).cwiseAbs().maxCoeff() < 1e-7 * a.K_bar.cwiseAbs().maxCoeff());
  CHECK((c.B_bar - a.B_bar).cwiseAbs().maxCoeff() < 1e-7 * a.B_bar.cwiseAbs().maxCoeff());
}
}}  // namespace BULLGEAR_UNITY_ID
