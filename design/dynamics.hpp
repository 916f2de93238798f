#pragma once
// The dynamic half of a design evaluation: build (or reuse) the bearing tables of a patched case,
// run a speed sweep of one condition and reduce it to what a designer compares between variants —
// the nonlinear speed region (points whose motion is not period-1), its width inside the operating
// range, and the peak-to-peak and RMS of chosen outputs against speed.
//
// Tables live in one directory, each named by its bearing's content hash (gear_dyn::table_name), so
// variants never collide, and generate_table reuses a file whose input hash matches: an unchanged
// bearing is never recomputed, across variants and across runs.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "design/design_result.hpp"
#include "common/unit_runner.hpp"
#include "gear_dyn/case.hpp"
#include "gear_dyn/simulation.hpp"
#include "gear_dyn/sweep.hpp"
#include "tables/generate.hpp"

namespace bullgear::design {

struct DynamicsOptions {
  std::string condition;                 // "" = the case's first condition
  gear_dyn::SweepOptions sweep;          // speeds, periods; threads = 1 inside a parallel what-if
  std::vector<std::string> outputs;      // DOFs / mesh forces summarised (p-p, RMS); first = regime
  double operating_from_rpm = 0.0;       // operating range for the nonlinear width (0, 0: none)
  double operating_to_rpm = 0.0;
  gear_dyn::SimulationOptions simulation;
  std::string tables_dir;                // root of the table cache
  int table_threads = 1;                 // threads of one table generation
  int table_points_speed = 0;            // 0: the operating range's default density
  int table_points_load = 0;
  // Where the units of one evaluation run (dist/: MPI ranks, docs/scale-out.md); null = here. With a
  // runner the load rows of the tables to generate are units, then the sweep segment, through the
  // checkpoint files under checkpoint_dir (required then); every process returns the summary that
  // the assembling process computed (UnitRunner::share), so all of them continue alike.
  UnitRunner* runner = nullptr;
  std::string checkpoint_dir;
  // "" when valid, else "field: problem" (common/validate.hpp), the checks that need no case:
  // sweep.* and simulation.* as their validate(), outputs not empty, the operating range 0:0 or
  // 0 < from < to, table_threads [0, 1024], table points 0 or [4, 1000]. validate_dynamics_options
  // adds the case-dependent ones (condition, output names).
  std::string validate() const;
};

// Serialises generation per input hash: two variants needing the same table wait for one another
// instead of computing it twice (or racing on the file).
class TableCache {
 public:
  std::string ensure(const tables::TableRequest& request, const tables::GenerateOptions& options);
  int generated() const;
  int reused() const;

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<std::mutex>> per_hash_;
  int generated_ = 0, reused_ = 0;
};

// Checks the options against a parsed case (condition, output names, sweep options, operating range)
// before any long computation; throws InputError naming the option.
void validate_dynamics_options(const gear_dyn::Case& c, const DynamicsOptions& options);

// Tables for `c` in tables_dir (through the cache), then the sweep and its summary. `tag` names the
// evaluation in messages.
DynamicsSummary run_case_dynamics(const gear_dyn::Case& c, const DynamicsOptions& options, const std::string& tag,
                                  TableCache& cache);

// Reduces a sweep (one segment) to the summary (exposed for tests).
DynamicsSummary summarise_sweep(const gear_dyn::SweepSegment& segment, const std::vector<std::string>& outputs,
                                double step_rpm, double operating_from_rpm, double operating_to_rpm);

// Width of the nonlinear region: each non-period-1 point stands for a cell of one step centred on
// it; cells of contiguous points join, and the width is their total length (inside [from, to] if
// to > from).
double nonlinear_width(const std::vector<double>& speeds_rpm, const std::vector<bool>& nonlinear, double step_rpm,
                       double from_rpm = 0.0, double to_rpm = 0.0);

}  // namespace bullgear::design
