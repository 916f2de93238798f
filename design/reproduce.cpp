#include "design/reproduce.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <thread>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/content_checksum.hpp"
#include "common/input_error.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "common/result_set.hpp"
#include "common/version.hpp"
#include "design/result_files.hpp"
#include "gear_dyn/sweep_csv.hpp"
#include "gear_dyn/sweep_simulation.hpp"
#include "gear_dyn/table_binding.hpp"
#include "tables/generate.hpp"
#include "tables/placed.hpp"

namespace bullgear::design {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The paper's statements per figure, copied into summary.json for side-by-side reading.
Json paper_statements() {
  return {{"1", "harmonic below ~1600 r/min; period doubling, chaos near 2280 r/min; multi-period again, harmonic from 3500 r/min"},
          {"2", "weaker nonlinearity than Condition 1 (no evolution beyond period 8); nonlinear region also ~1600-3500 r/min"},
          {"3", "bifurcation after ~1800 r/min, only period 2, harmonic after ~3000 r/min"},
          {"spectra", "f_m and 2 f_m; f_m/2 from 1500 to 3500 r/min, f_m/4 and f_m/8 from 2000 to 3000 r/min (Conditions 1, 2); "
                      "Condition 3 only f_m/2 between 1700 and 3000 r/min"},
          {"correlation", "Condition 1 vs 2: frequency domain > 0.95, time domain > 0.6; ~1 below 1000 and above 3200 r/min"}};
}

// The case's table requests (gear_dyn::table_requests: the names and ranges the runtime looks for),
// so that an existing table with the same input hash is reused.
// With a runner, the load rows of every table are its units (tables/placed.hpp), their files in
// checkpoint_dir; a process that does not assemble gets no entries.
std::vector<ReproduceTableEntry> build_tables(const gear_dyn::Case& c, const std::string& dir, int threads, bool quiet,
                                              double& seconds, UnitRunner* runner, const std::string& checkpoint_dir) {
  std::vector<ReproduceTableEntry> entries;
  const auto t0 = Clock::now();
  tables::GenerateOptions g;
  g.threads = threads;
  g.quiet = quiet;
  g.output_dir = dir;
  const std::vector<tables::TableRequest> requests = gear_dyn::table_requests(c);
  std::vector<tables::GenerateResult> placed;
  if (runner) {
    std::vector<tables::PlacedTable> all;
    for (const auto& q : requests) all.push_back({q, tables::table_path(dir, q)});
    long rows = 0;
    for (const auto& q : requests) rows += static_cast<long>(tables::resolve_request(q, g).load_n.size());
    Progress progress("reproduce tables", rows, quiet);
    placed = tables::generate_tables_placed(all, g, *runner, checkpoint_dir, &progress);
    progress.finish();
    if (!runner->assembles()) return entries;
  }
  for (size_t i = 0; i < requests.size(); ++i) {
    const tables::TableRequest& q = requests[i];
    const tables::GenerateResult res = runner ? placed[i] : tables::generate_table(q, g);
    for (const auto& w : res.warnings) std::fprintf(stderr, "bullgear reproduce: warning: %s\n", w.c_str());
    if (!quiet)
      std::fprintf(stderr, "table %s: %s, %d points, %.1f s\n", res.path.c_str(), res.reused ? "reused" : "generated",
                   res.points, res.seconds);
    if (res.non_converged > 0)
      throw std::runtime_error("table " + res.path + ": " + std::to_string(res.non_converged) + " points did not converge");
    entries.push_back({q.name, res.path, res.reused, res.points, res.seconds});
  }
  seconds = seconds_since(t0);
  return entries;
}

Json correlation_summary(const std::vector<gear_dyn::CorrelationPoint>& pts) {
  double min_t = 1e300, min_f = 1e300, sum_t = 0, sum_f = 0;
  int nt = 0, nf = 0;
  for (const auto& p : pts) {
    if (p.time_defined) {
      min_t = std::min(min_t, p.time_r);
      sum_t += p.time_r;
      ++nt;
    }
    if (p.frequency_defined) {
      min_f = std::min(min_f, p.frequency_r);
      sum_f += p.frequency_r;
      ++nf;
    }
  }
  Json j = {{"points", pts.size()}};
  if (nt) j["time"] = {{"min", min_t}, {"mean", sum_t / nt}};
  if (nf) j["frequency"] = {{"min", min_f}, {"mean", sum_f / nf}};
  return j;
}

std::shared_ptr<const gear_dyn::Case> load_reproduce_case(const ReproduceOptions& o) {
  if (o.support_model.empty()) return std::make_shared<const gear_dyn::Case>(gear_dyn::load_case(o.case_path));
  Json tree = gear_dyn::expand_case(o.case_path);
  gear_dyn::set_support_model(tree, gear_dyn::support_model_from_name(o.support_model, "--support-model"));
  return std::make_shared<const gear_dyn::Case>(gear_dyn::parse_case(tree, o.case_path));
}

// The summary without run_time_s.plotting/total, files and checksum (reproduce_summary_text adds them).
Json summary_core(const ReproduceResult& r, Json& correlation) {
  const gear_dyn::Case& c = *r.c;
  Json summary;
  summary["case"] = c.source;
  summary["case_hash"] = c.hash;
  summary["bullgear"] = {{"version", kVersion}, {"git_commit", kGitCommit}};
  summary["quick"] = r.options.quick;
  summary["support_model"] = gear_dyn::support_models_json(c);
  summary["settings"] = gear_dyn::sweep_settings_json(r.options.sweep);
  summary["settings"]["steps_per_period"] = r.options.simulation.steps_per_mesh_period;
  summary["conditions"] = Json::object();
  summary["run_time_s"] = {{"tables", r.tables_s},
                           {"conditions", Json::object()},
                           {"sweeps_wall", r.sweeps_wall_s},
                           {"modes", r.modes_s}};
  for (const auto& seg : r.sweep.segments) {
    Json j = gear_dyn::segment_summary(seg, "y4", 2);
    j["F24"] = gear_dyn::segment_summary(seg, "F24", 2)["nonlinear_regions_merged"];
    const gear_dyn::ConditionSpec& spec = c.condition(seg.condition);
    j["load_factor"] = spec.load_factor;
    j["coefficients"] = spec.mode == gear_dyn::CoefficientMode::frozen
                            ? "tables frozen at " + format_number(spec.frozen_input_speed_rpm) + " r/min input"
                            : std::string("tables at the running speed");
    summary["conditions"][seg.condition] = j;
    summary["run_time_s"]["conditions"][seg.condition] = seg.wall_s;
  }
  summary["correlation"] = correlation;
  Json tables = Json::array();
  for (const auto& t : r.tables)
    tables.push_back({{"bearing", t.bearing}, {"path", t.path}, {"reused", t.reused}, {"points", t.points},
                      {"seconds", t.seconds}});
  summary["tables"] = tables;
  summary["paper"] = paper_statements();
  summary["failed_points"] = r.failed_points;
  return summary;
}

}  // namespace

const std::vector<double>& reproduce_time_signal_rpm() {
  static const std::vector<double> rpm = {1000, 2000, 2500, 4000};  // Fig. 8
  return rpm;
}

ReproduceOptions ReproduceOptions::quick_settings() {
  ReproduceOptions o;
  o.quick = true;
  o.sweep.step_rpm = 250;
  o.sweep.transient_periods = 40;
  o.sweep.initial_transient_periods = 2 * o.sweep.transient_periods;
  o.sweep.record_periods = 16;
  o.simulation.steps_per_mesh_period = 32;
  return o;
}

std::string ReproduceOptions::validate() const {
  if (case_path.empty()) return "case_path: a case file is required";
  if (out_dir.empty()) return "out_dir: an output directory is required";
  if (simulation.steps_per_mesh_period < 4 || simulation.steps_per_mesh_period > 100000)
    return "steps_per_mesh_period: " + std::to_string(simulation.steps_per_mesh_period) + " is outside [4, 100000]";
  if (!support_model.empty()) {
    try {
      gear_dyn::support_model_from_name(support_model, "support_model");
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  try {
    gear_dyn::validate_sweep_options(sweep);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

ReproduceResult run_reproduce(const ReproduceOptions& o) {
  ReproduceResult r;
  r.started = Clock::now();
  r.options = o;
  gear_dyn::SweepOptions& s = r.options.sweep;
  gear_dyn::SimulationOptions& sim = r.options.simulation;
  const std::string& out = o.out_dir;
  sim.tables_dir = o.tables_dir.empty() ? (fs::path(out) / "tables").string() : o.tables_dir;
  r.options.tables_dir = sim.tables_dir;
  r.c = load_reproduce_case(o);
  const auto& c = r.c;
  for (const auto& cond : c->conditions) r.conditions.push_back(cond.name);
  if (r.conditions.empty()) throw InputError(c->source, "the case defines no conditions");
  r.outputs = {"y4", "F24"};
  UnitRunner* runner = o.runner;
  const bool writes = !runner || runner->writes();
  const bool quiet = o.quiet || !writes;  // MPI workers show nothing
  if (writes) r.lock = lock_output_directory(out);

  // 1. Tables.
  r.tables = build_tables(*c, sim.tables_dir, s.threads, quiet, r.tables_s, runner, (fs::path(out) / "checkpoint").string());
  // On a worker the tables may not be written yet (rank 0 writes them after the last row); the
  // sweep units below read them only once rank 0 hands them out, after it has checked them here.
  if (writes) gear_dyn::check_sweep_inputs(*c, r.conditions, sim, r.outputs);

  // 2. Sweeps: every condition upwards, in parallel.
  s.direction = gear_dyn::SweepDirection::up;
  s.checkpoint_dir = (fs::path(out) / "checkpoint").string();
  s.resume = !o.fresh;
  s.time_signal_outputs = {"y4"};
  s.full_time_signal_rpm = reproduce_time_signal_rpm();
  s.identity = {{"case_hash", c->hash}, {"outputs", r.outputs}, {"steps_per_period", sim.steps_per_mesh_period},
                {"tables_dir", sim.tables_dir}};
  const auto t_sweeps = Clock::now();
  {
    Progress progress("reproduce", static_cast<long>(gear_dyn::sweep_speeds(s, s.direction).size() * r.conditions.size()),
                      quiet);
    s.runner = runner;
    if (runner) runner->set_progress(&progress);
    try {
      r.sweep = gear_dyn::run_sweeps(gear_dyn::simulation_factory(c, sim, r.outputs), r.conditions, s, &progress);
    } catch (const InputError& e) {
      if (fs::path(e.field()).filename() == "sweep_settings.json")  // settings changed: start afresh
        throw InputError(e.field(), std::string(e.what()).substr(e.field().size() + 2) + " (use --fresh)");
      throw;
    }
    if (runner) runner->set_progress(nullptr);
    progress.finish();
  }
  s.runner = nullptr;  // the options as run, kept in the result, must not refer to the runner
  if (runner && !runner->assembles()) {
    r.assembled = false;
    return r;
  }
  for (const auto& seg : r.sweep.segments)
    for (const auto& w : seg.warnings) std::fprintf(stderr, "bullgear reproduce: warning: %s\n", w.c_str());
  r.sweeps_wall_s = seconds_since(t_sweeps);
  for (const auto& seg : r.sweep.segments)
    for (const auto& p : seg.points) r.failed_points += !p.ok;

  // 3. Campbell diagram of every condition (which resonances the nonlinear band sits on), 50 r/min steps.
  const auto t_modes = Clock::now();
  std::vector<double> modal_rpm;
  for (double v = s.from_rpm; v <= s.to_rpm + 1e-9; v += 50.0) modal_rpm.push_back(v);
  // The conditions are independent: one thread each (up to --threads), results in condition order.
  r.modes.resize(r.conditions.size());
  std::vector<std::exception_ptr> errors(r.conditions.size());
  std::atomic<size_t> next{0};
  auto modes_worker = [&] {
    for (size_t k = next++; k < r.conditions.size(); k = next++) {
      try {
        gear_dyn::Simulation msim(*c, r.conditions[k], sim);
        gear_dyn::CampbellOptions mo;
        mo.max_frequency_hz = 2.5 * msim.system().input_teeth * s.to_rpm / 60.0;  // up to 2.5 f_m at top speed
        r.modes[k] = {r.conditions[k], gear_dyn::campbell_diagram(msim, modal_rpm, mo)};
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t n_modes_threads = std::min<size_t>(s.threads > 0 ? static_cast<size_t>(s.threads) : hw, r.conditions.size());
  {
    std::vector<std::thread> pool;
    for (size_t i = 1; i < n_modes_threads; ++i) pool.emplace_back(modes_worker);
    modes_worker();
    for (auto& th : pool) th.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);  // the first condition's error, as the sequential loop threw it
  r.modes_s = seconds_since(t_modes);
  return r;
}

std::string reproduce_summary_text(const ReproduceResult& r, const Json& file_checksums,
                                   const std::vector<std::string>& files, double plotting_s) {
  Json correlation = nullptr;
  if (r.conditions.size() >= 2) {
    const gear_dyn::SweepSegment* c1 = r.sweep.segment(r.conditions[0], "up");
    const gear_dyn::SweepSegment* c2 = r.sweep.segment(r.conditions[1], "up");
    correlation = correlation_summary(gear_dyn::correlate_segments(*c1, *c2, "y4"));
    correlation["conditions"] = {r.conditions[0], r.conditions[1]};
    correlation["output"] = "y4";
    correlation["file"] = "correlation_c1_c2.csv";
  }
  Json summary = summary_core(r, correlation);
  summary["file_checksums"] = file_checksums;
  summary["run_time_s"]["plotting"] = plotting_s;
  summary["run_time_s"]["total"] = seconds_since(r.started);
  Json f = files;
  f.push_back("summary.json");
  summary["files"] = f;
  add_provenance(summary, input_files_if_present({r.options.case_path}));
  add_checksum(summary);
  return summary.dump(1) + "\n";
}

ReproduceWritten write_reproduce_results(const ReproduceResult& r) {
  ResultSet set(r.options.out_dir);
  ReproduceWritten w;
  w.files = stage_sweep_files(set, r.sweep, r.outputs);
  auto put = [&](const std::string& name, const std::string& text) {
    set.add(name, text);
    w.files.push_back(name);
  };
  const gear_dyn::SweepSegment* c1 = r.sweep.segment(r.conditions[0], "up");
  if (r.conditions.size() >= 2) {
    const gear_dyn::SweepSegment* c2 = r.sweep.segment(r.conditions[1], "up");
    put("correlation_c1_c2.csv", gear_dyn::correlation_csv(*c1, *c2, "y4"));
  }
  put("time_signals_y4_condition1.csv", gear_dyn::time_signals_csv(*c1, "y4", reproduce_time_signal_rpm()));
  for (const auto& m : r.modes) {
    Json doc = gear_dyn::campbell_json(m.diagram);
    doc["case"] = r.c->source;
    doc["case_hash"] = r.c->hash;
    doc["condition"] = m.condition;
    // No provenance block here: these files belong to the result set whose summary.json carries it
    // and lists their checksums, which must not depend on the run's time (docs/robustness.md).
    const std::string dir = "modes_condition" + m.condition;
    put(dir + "/modes.csv", gear_dyn::campbell_csv(m.diagram));
    put(dir + "/modes.json", doc.dump(1) + "\n");
  }
  w.file_checksums = set.checksums();
  set.publish("summary.json", reproduce_summary_text(r, w.file_checksums, w.files, 0.0));
  return w;
}

ReproducePlotOutcome draw_reproduce_figures(const ReproduceResult& r, const ReproduceWritten& w,
                                            const ReproducePlotOptions& p) {
  ReproducePlotOutcome outcome;
  const std::string& out = r.options.out_dir;
  const auto t_plot = Clock::now();
  // One interpreter draws Figures 5-11 and every condition's Campbell diagram (modes_condition<c> ->
  // campbell_condition<c>.png) in one pool of workers: the figures in parallel, matplotlib imported once.
  const std::string cmd = p.python + " '" + p.reproduction_script + "' '" + out + "'" + (r.options.quiet ? " --quiet" : "") +
                          " --campbell-script '" + p.campbell_script + "'";
  const int rc = std::system(cmd.c_str());
  outcome.status = (rc != -1 && WIFEXITED(rc)) ? WEXITSTATUS(rc) : 1;
  outcome.seconds = seconds_since(t_plot);
  if (outcome.status == 3) {
    std::fprintf(stderr, "bullgear reproduce: warning: matplotlib is not available to %s; figures skipped "
                         "(install python3-matplotlib, then run: %s)\n", p.python.c_str(), cmd.c_str());
    outcome.status = 0;
  }
  write_file_atomic((fs::path(out) / "summary.json").string(),
                    reproduce_summary_text(r, w.file_checksums, w.files, outcome.seconds));
  return outcome;
}

void print_reproduce_summary(const ReproduceResult& r, double plotting_s) {
  if (r.options.quiet) return;
  std::fprintf(stderr, "bullgear reproduce: tables %.1f s, sweeps %.1f s, plotting %.1f s -> %s\n", r.tables_s,
               r.sweeps_wall_s, plotting_s, r.options.out_dir.c_str());
  Json correlation = nullptr;
  const Json summary = summary_core(r, correlation);
  for (const auto& [name, j] : summary["conditions"].items()) {
    std::string regions;
    for (const auto& reg : j["nonlinear_regions_merged"])
      regions += (regions.empty() ? "" : ", ") + format_number(reg["from_rpm"].get<double>()) + "-" +
                 format_number(reg["to_rpm"].get<double>()) + " r/min";
    std::fprintf(stderr, "  condition %s: nonlinear region(s) of y4: %s\n", name.c_str(),
                 regions.empty() ? "none (period-1 everywhere)" : regions.c_str());
  }
}

}  // namespace bullgear::design
