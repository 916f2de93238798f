#include "design/optimize_case.hpp"

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/output_lock.hpp"
#include "common/provenance.hpp"
#include "common/result_set.hpp"
#include "common/validate.hpp"
#include "design/case_study.hpp"
#include "design/dynamics.hpp"
#include "design/optimize_report.hpp"
#include "gear_dyn/case.hpp"

namespace bullgear::design {

CaseOptimizeResult run_case_optimization(const CaseOptimizeOptions& o) {
  if (o.free.empty()) throw InputError("--free", "at least one --free PATH=LO:HI is required");
  throw_if_invalid(o.validate());
  resolve_algorithm(o.algorithm, o.objective.info.needs_dynamics, !o.constraints.empty());
  return run_case_optimization(gear_dyn::expand_case(o.case_path), o);
}

CaseOptimizeResult run_case_optimization(const Json& expanded, const CaseOptimizeOptions& o) {
  if (o.free.empty()) throw InputError("--free", "at least one --free PATH=LO:HI is required");
  throw_if_invalid(o.validate());
  CaseOptimizeResult result;
  result.case_path = o.case_path;
  OptimizeSetup& s = result.setup;
  s.free = o.free;
  s.objective = o.objective;
  s.constraints = o.constraints;
  s.options.max_evaluations = o.max_evaluations;
  s.options.algorithm = o.algorithm;
  s.options.rugged = s.objective.info.needs_dynamics;
  s.options.seed = o.seed;
  s.options.x_tolerance = o.x_tolerance;
  resolve_algorithm(s.options.algorithm, s.options.rugged, !s.constraints.empty());
  const std::string case_path = o.case_path;

  s.base = expanded;
  const gear_dyn::Case base_case = gear_dyn::parse_case(s.base, case_path);
  const std::string condition = o.condition.empty() ? base_case.conditions.at(0).name : o.condition;
  base_case.condition(condition);
  const std::vector<double> speeds = o.speeds_rpm.empty() ? default_operating_speeds(base_case) : o.speeds_rpm;
  for (double v : speeds) check_range("--speeds-rpm", v, Range::positive());
  const auto base_sites = case_bearing_sites(base_case, condition, speeds);
  std::vector<std::string> free_paths;
  for (const auto& f : s.free) free_paths.push_back(f.path);
  s.scope = affected_sites(base_sites, free_paths);
  s.validate = [case_path](const Json& t) { validate_case_tree(t, case_path); };

  const bool dynamic = s.objective.info.needs_dynamics;
  result.dynamic = dynamic;
  EvaluationCapabilities caps;
  caps.dynamics = true;  // every case can be swept
  caps.operating_range = o.dynamics.operating_range_rpm.has_value();
  caps.dof_names = case_dof_names(base_case);
  for (const auto& m : case_mesh_names(base_case)) caps.dof_names.push_back(m);
  for (const auto& site : base_sites) caps.bearing_names.push_back(site.name);
  check_objective(s.objective, caps);
  if ((!dynamic || !s.constraints.empty()) && base_sites.empty())
    throw InputError("--objective", "the case has no solved (non-constant) bearing: film objectives and constraints "
                                    "cannot be evaluated");
  DynamicsOptions dyn;
  if (dynamic) {
    dyn = dynamics_options_for(base_case, condition, o.out_dir, o.dynamics);
    if (s.objective.info.name == "peak_to_peak")
      dyn.outputs = peak_to_peak_outputs(s.objective.argument, dyn, o.dynamics.outputs.has_value());
    dyn.sweep.threads = o.threads;
    dyn.table_threads = o.threads;
    dyn.runner = o.runner;
    dyn.checkpoint_dir = (std::filesystem::path(o.out_dir) / "checkpoint").string();
    validate_dynamics_options(base_case, dyn);
  } else if (o.dynamics.has_sweep_settings() || o.dynamics.operating_range_rpm) {
    throw InputError("--objective", "sweep options were given but \"" + s.objective.text + "\" is a bearing-only objective");
  }
  validate_free_ranges(s.base, s.free, s.validate);

  FilmCache film_cache;
  TableCache table_cache;
  std::atomic<int> counter{0};
  const bool quiet = o.quiet;
  s.evaluate = [&](const Json& tree) {
    const int k = ++counter;
    const gear_dyn::Case c = gear_dyn::parse_case(tree, case_path);
    DesignResult d;
    d.bearings = evaluate_sites(tree, case_bearing_sites(c, condition, speeds), {}, &film_cache);
    if (dynamic) d.dynamics = run_case_dynamics(c, dyn, "evaluation_" + std::to_string(k), table_cache);
    if (!quiet) std::fprintf(stderr, "optimize: evaluation %d done\n", k);
    return d;
  };
  result.report = run_optimization(s);
  s.evaluate = nullptr;  // it refers to this call's caches
  s.validate = nullptr;
  return result;
}

void write_optimize_results(const CaseOptimizeResult& r, const std::string& out) {
  // one writer per --out; the four files published together, optimize.json last (docs/robustness.md)
  ensure_directory(out);
  const OutputLock lock(directory_lock_path(out), "--out " + out);
  remove_stale_temporaries(out);
  ResultSet set(out);
  set.add("history.csv", optimize_history_csv(r.setup, r.report));
  set.add("comparison.csv", r.dynamic ? sweep_comparison_csv(r.report) : bearing_comparison_csv(r.report));
  set.add("best_case.json", r.report.best_tree.dump(2) + "\n");
  // best_case.json is a case file (an input for bullgear run/sweep/...), so it carries no provenance
  // block: optimize.json, published with it, has it.
  Json doc = optimize_json(r.setup, r.report, r.case_path);
  add_provenance(doc, input_files_if_present({r.case_path}));
  set.publish("optimize.json", doc.dump(2) + "\n");
}

}  // namespace bullgear::design
