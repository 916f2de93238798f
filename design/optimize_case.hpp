#pragma once
// `optimize` as a library call on a case file: the setup the CLI builds (scope of the bearing
// constraints, what the evaluation can provide, the dynamics options of a dynamic objective, the
// validation of every bound before the first evaluation), the NLopt run, and the writer of its
// result files. `bullgear optimize` and the Python `bullgear.optimize` are thin shells over these.
#include <string>
#include <vector>

#include "common/unit_runner.hpp"
#include "design/dynamics_request.hpp"
#include "design/objectives.hpp"
#include "design/optimize.hpp"
#include "design/optimizer.hpp"
#include "design/parameter_spec.hpp"

namespace bullgear::design {

struct CaseOptimizeOptions {
  std::string case_path;                 // required
  std::vector<FreeSpec> free;            // required (parse_free("PATH=LO:HI"))
  Objective objective;                   // required (parse_objective("min_film_thickness", ...))
  std::vector<Constraint> constraints;   // parse_constraint("min_film_thickness_m>=X")
  std::string condition;                 // "" = the case's first
  std::vector<double> speeds_rpm;        // bearing operating points; empty = default_operating_speeds
  int max_evaluations = 40;
  Algorithm algorithm = Algorithm::automatic;
  unsigned seed = 12345;                 // esch, isres
  double x_tolerance = 1e-4;             // fraction of each range, in (0, 0.5]
  int threads = 0;                       // threads of one sweep / table generation (0: all cores)
  std::string out_dir = "optimize";      // tables of dynamic objectives go to out_dir/tables
  bool quiet = false;                    // no "evaluation N done" lines on stderr
  DynamicsRequest dynamics;              // sweep settings of a dynamic objective (none for bearing objectives)
  // Where the units of each evaluation of a dynamic objective run (dist/: MPI ranks; docs/scale-out.md):
  // its new tables' load rows, then its sweep, through out_dir/checkpoint. Every process runs the
  // same optimiser on the same values (rank 0 shares each evaluation's summary), so all of them take
  // the same steps. Null: this process.
  UnitRunner* runner = nullptr;
  // "" when valid, else "field: problem" (common/validate.hpp): free not empty, max_evaluations
  // [1, 100000], seed [0, 2^31 - 1], x_tolerance (0, 0.5], threads [0, 256], every speeds_rpm
  // (0, inf), then DynamicsRequest's own (CLI-named) message. run_case_optimization throws it first.
  std::string validate() const;
};

struct CaseOptimizeResult {
  std::string case_path;
  bool dynamic = false;      // the objective needed a sweep per evaluation
  OptimizeSetup setup;       // as run (its evaluate/validate callbacks are cleared)
  OptimizeReport report;
};

// Validates everything before the first evaluation (InputError naming the option), then optimises.
CaseOptimizeResult run_case_optimization(const CaseOptimizeOptions& o);
// The same on an already expanded (possibly patched) case tree; o.case_path names it (messages, JSON).
CaseOptimizeResult run_case_optimization(const Json& expanded, const CaseOptimizeOptions& o);

// optimize.json, history.csv, comparison.csv and best_case.json in out_dir, published together
// (optimize.json last) under the directory's lock.
void write_optimize_results(const CaseOptimizeResult& r, const std::string& out_dir);

}  // namespace bullgear::design
