// One complete journal-bearing point (equilibrium + 8 coefficients) at the default grid, for the
// plain and the two-axial-groove (Lund & Thomsen) bearing at eps ~ 0.5; single thread.
// Plain timed loop: each repeat times `inner` points, the median over repeats is reported
// (the machine is shared: compare medians and ratios, not single runs).
//   bench_journal [repeats=15] [inner=10] [umfpack|cholmod] [NCxNA]
// (film-block solver, JournalOptions::factorization; grid, default 72x32)
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bearing_fd/journal.hpp"
#include "bench/bench_support.hpp"

using bullgear::bench::thread_cpu_ms;
using bullgear::bench::median;

using namespace bullgear::bearing_fd;

namespace {

JournalBearing make(bool grooved) {
  JournalBearing b;
  b.name = grooved ? "lund_thomsen_1978" : "plain L/D 0.5";
  b.diameter_m = 0.1;
  b.length_m = 0.05;
  b.radial_clearance_m = 1e-4;
  b.viscosity_pa_s = 0.02;
  if (grooved) b.lands = {{0.0, 160.0}, {180.0, 160.0}};
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 15;
  const int inner = argc > 2 ? std::atoi(argv[2]) : 10;
  JournalOptions options;
  if (argc > 3 && std::string(argv[3]) == "cholmod") options.factorization = FvFactorization::cholmod;
  if (argc > 4 && std::sscanf(argv[4], "%dx%d", &options.n_circumferential, &options.n_axial) != 2) return 2;
  std::printf("grid %dx%d, %s, %d repeats x %d points, median ms per complete point\n",
              options.n_circumferential > 0 ? options.n_circumferential : kDefaultGridCircumferential,
              options.n_axial > 0 ? options.n_axial : kDefaultGridAxial,
              options.factorization == FvFactorization::cholmod ? "CHOLMOD" : "UMFPACK", repeats, inner);
  for (bool grooved : {false, true}) {
    const JournalBearing b = make(grooved);
    // S = 0.58 -> eps ~ 0.48 for both bearings (Lund & Thomsen row 7)
    const double r_over_c = 0.5 * b.diameter_m / b.radial_clearance_m;
    const double load = b.viscosity_pa_s * 50.0 * b.length_m * b.diameter_m / 0.58 * r_over_c * r_over_c;
    const JournalOperatingPoint p{3000.0, load, 0.0};
    for (bool warm : {false, true}) {
      JournalResult last = solve_journal(b, p, options);
      const JournalWarmStart ws{last.eccentricity_ratio * 1.02, last.attitude_angle_rad + 0.02};  // a neighbouring point
      std::vector<double> ms, cpu;
      for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = thread_cpu_ms();
        for (int k = 0; k < inner; ++k) last = solve_journal(b, p, options, warm ? &ws : nullptr);
        const double c1 = thread_cpu_ms();
        const auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count() / inner);
        cpu.push_back((c1 - c0) / inner);
      }
      std::printf("%-20s %-11s eps %.4f  %2d Newton  %3d factorisations  median CPU %.3f ms  median wall %.3f ms\n",
                  b.name.c_str(), warm ? "warm start" : "cold start", last.eccentricity_ratio,
                  last.equilibrium_iterations, last.factorizations, median(cpu), median(ms));
    }
  }
  return 0;
}
