#include "design/dynamics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/atomic_file.hpp"
#include "common/content_checksum.hpp"
#include "common/hash.hpp"
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include "common/input_error.hpp"
#include "common/validate.hpp"
#include "design/case_study.hpp"
#include "gear_dyn/sweep_simulation.hpp"
#include "gear_dyn/table_binding.hpp"
#include "common/errors.hpp"
#include "design/variant_checkpoint.hpp"
#include "tables/placed.hpp"

namespace bullgear::design {

static std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}


std::string TableCache::ensure(const tables::TableRequest& request, const tables::GenerateOptions& options) {
  // One lock per table file: variants sharing a bearing definition share its table.
  const std::string path = tables::table_path(options.output_dir, request);
  std::shared_ptr<std::mutex> lock;
  {
    std::lock_guard<std::mutex> g(mutex_);
    auto& slot = per_hash_[path];
    if (!slot) slot = std::make_shared<std::mutex>();
    lock = slot;
  }
  std::lock_guard<std::mutex> g(*lock);
  // Across processes too (MPI ranks, shards sharing a directory): the first one generates the
  // table, the others wait on an flock(2) of <table>.gen.lock and then reuse the file, instead of
  // all computing the same table at once. The kernel drops the lock with a process that dies.
  const int fd = ::open((path + ".gen.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd >= 0) ::flock(fd, LOCK_EX);
  tables::GenerateResult r;
  try {
    r = tables::generate_table(request, options);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    throw;
  }
  if (fd >= 0) ::close(fd);
  {
    std::lock_guard<std::mutex> g2(mutex_);
    (r.reused ? reused_ : generated_)++;
  }
  return r.path;
}

int TableCache::generated() const { return generated_; }
int TableCache::reused() const { return reused_; }

void validate_dynamics_options(const gear_dyn::Case& c, const DynamicsOptions& o) {
  const std::string cond = o.condition.empty() ? c.conditions.at(0).name : o.condition;
  c.condition(cond);
  gear_dyn::validate_sweep_options(o.sweep);
  if (o.outputs.empty()) throw InputError("--outputs", "at least one DOF or mesh force is required");
  std::vector<std::string> valid = case_dof_names(c);
  const auto meshes = case_mesh_names(c);
  valid.insert(valid.end(), meshes.begin(), meshes.end());
  for (const auto& name : o.outputs)
    if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
      std::string list;
      for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
      throw InputError("--outputs", "\"" + name + "\" is not a DOF or mesh force of this case (valid: " + list + ")");
    }
  if (o.operating_to_rpm != 0.0 || o.operating_from_rpm != 0.0) {
    check_range("--operating-range", o.operating_from_rpm, Range::positive());
    if (!(o.operating_to_rpm > o.operating_from_rpm))
      throw InputError("--operating-range", "needs FROM < TO (got " + format_number(o.operating_from_rpm) + ":" +
                                                format_number(o.operating_to_rpm) + ")");
  }
  if (o.tables_dir.empty()) throw InputError("--out", "a directory for the bearing tables is required");
  throw_if_invalid(o.validate());  // the remaining case-independent checks, by member name
}

double nonlinear_width(const std::vector<double>& speeds, const std::vector<bool>& nonlinear, double step,
                       double from, double to) {
  // Sort the points by speed (down-sweeps come reversed), then join the cells.
  std::vector<std::pair<double, bool>> p;
  for (size_t i = 0; i < speeds.size() && i < nonlinear.size(); ++i) p.push_back({speeds[i], nonlinear[i]});
  std::sort(p.begin(), p.end());
  const bool clip = to > from;
  double width = 0.0, covered_to = -1e300;
  for (const auto& [s, nl] : p) {
    if (!nl) continue;
    double a = std::max(s - 0.5 * step, covered_to), b = s + 0.5 * step;
    covered_to = b;
    if (clip) {
      a = std::max(a, from);
      b = std::min(b, to);
    }
    if (b > a) width += b - a;
  }
  return width;
}

DynamicsSummary summarise_sweep(const gear_dyn::SweepSegment& seg, const std::vector<std::string>& outputs,
                                double step, double from, double to) {
  DynamicsSummary d;
  d.computed = true;
  d.condition = seg.condition;
  d.operating_from_rpm = from;
  d.operating_to_rpm = to;
  std::vector<bool> nl;
  for (const auto& name : outputs) {  // every output is listed, even when no speed integrated
    d.peak_to_peak[name];
    d.rms[name];
  }
  for (const auto& p : seg.points) {
    if (!p.ok) {
      // Divergence or Newton failure: listed, and counted as nonlinear (worse than any regime).
      d.failed_speeds_rpm.push_back(p.speed_rpm);
      d.failures.push_back(format_number(p.speed_rpm) + " rpm: " + p.error);
      continue;
    }
    d.speeds_rpm.push_back(p.speed_rpm);
    const gear_dyn::OutputRecord* main = p.output(outputs.front());
    const bool period1 = main && main->periodicity.kind == gear_dyn::MotionKind::periodic && main->periodicity.period == 1;
    nl.push_back(!period1);
    d.regime.push_back(main ? main->periodicity.label() : "?");
    for (const auto& name : outputs) {
      const gear_dyn::OutputRecord* r = p.output(name);
      d.peak_to_peak[name].push_back(r ? r->stats.peak_to_peak : 0.0);
      d.rms[name].push_back(r ? r->stats.rms : 0.0);  // includes the mean, as the sweep tables
    }
  }
  // Regions from the classifier's own run detection on the sorted sweep.
  std::vector<size_t> order(d.speeds_rpm.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return d.speeds_rpm[a] < d.speeds_rpm[b]; });
  for (size_t k = 0; k < order.size();) {
    if (!nl[order[k]]) {
      ++k;
      continue;
    }
    size_t e = k;
    while (e + 1 < order.size() && nl[order[e + 1]]) ++e;
    d.nonlinear_regions.push_back({d.speeds_rpm[order[k]], d.speeds_rpm[order[e]]});
    k = e + 1;
  }
  std::vector<double> all_speeds = d.speeds_rpm;
  std::vector<bool> all_nl = nl;
  for (double s : d.failed_speeds_rpm) {
    all_speeds.push_back(s);
    all_nl.push_back(true);
  }
  d.nonlinear_width_rpm = nonlinear_width(all_speeds, all_nl, step);
  d.nonlinear_width_in_range_rpm = to > from ? nonlinear_width(all_speeds, all_nl, step, from, to) : 0.0;
  return d;
}

DynamicsSummary run_case_dynamics(const gear_dyn::Case& c, const DynamicsOptions& o, const std::string& tag,
                                  TableCache& cache) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string condition = o.condition.empty() ? c.conditions.at(0).name : o.condition;
  // Tables of every solved bearing: named by the bearing's content hash (gear_dyn::table_name), so
  // variants share one directory, and generate_table reuses a file whose input hash matches.
  (void)tag;  // one shared directory; kept for messages of future per-evaluation files
  //
  // A table's axes follow the variant's operating range (its loads), so the bearing alone does not
  // name it: two variants with one bearing and different loads used to write the same file, and
  // whichever wrote last won (results depended on timing: threads, MPI ranks). Each request is
  // therefore cached under its full identity, tables_dir/cache/<name>_<request hash>.table.json,
  // and the variant reads a copy under the name the simulation looks up, in a directory named by
  // the hash of all its requests (tables_dir/sets/<hash>/): identical requests share one file.
  const std::string cache_dir = (std::filesystem::path(o.tables_dir) / "cache").string();
  ensure_directory(cache_dir);
  tables::GenerateOptions g;
  g.threads = o.table_threads;
  g.quiet = true;
  g.output_dir = cache_dir;
  std::vector<std::pair<std::string, std::string>> files;  // cached path, name the simulation looks up
  std::vector<tables::PlacedTable> placed;                 // with a runner: generated together below
  std::string set_key;
  for (tables::TableRequest req : gear_dyn::table_requests(c)) {
    if (o.table_points_speed > 0) req.n_speed = o.table_points_speed;
    if (o.table_points_load > 0) req.n_load = o.table_points_load;
    const std::string lookup = req.name;
    const std::string key = hash_hex(Json{req.bearing, hex_double(req.speed_min_rpm), hex_double(req.speed_max_rpm),
                                          hex_double(req.load_min_n), hex_double(req.load_max_n), req.n_speed, req.n_load}
                                         .dump());
    req.name = lookup + "_" + key.substr(0, 8);
    if (o.runner) {
      placed.push_back({req, tables::table_path(cache_dir, req)});
      files.push_back({placed.back().path, lookup});
    } else {
      files.push_back({cache.ensure(req, g), lookup});
    }
    set_key += key;
  }
  UnitRunner* runner = o.runner;
  const bool writes = !runner || runner->writes();
  // With a runner: the rows of the tables not yet in the cache as units over the processes; only
  // the writing process writes the tables (and the set below), after every row is done.
  if (runner) (void)tables::generate_tables_placed(placed, g, *runner, (std::filesystem::path(cache_dir) / "checkpoint").string());
  tables::TableRequest named;
  const std::string set_dir = (std::filesystem::path(o.tables_dir) / "sets" / hash_hex(set_key).substr(0, 12)).string();
  if (writes) ensure_directory(set_dir);
  for (const auto& [cached, lookup] : files) {
    if (!writes) break;
    named.name = lookup;
    const std::string dest = tables::table_path(set_dir, named);
    const std::string content = read_text_file(cached);
    if (!std::filesystem::exists(dest) || read_text_file(dest) != content) write_file_atomic(dest, content);
  }
  gear_dyn::SimulationOptions sim = o.simulation;
  sim.tables_dir = set_dir;
  gear_dyn::SweepOptions sw = o.sweep;
  sw.checkpoint_dir.clear();
  sw.resume = false;
  if (sw.direction == gear_dyn::SweepDirection::both) sw.direction = gear_dyn::SweepDirection::up;
  if (runner) {
    // The segment as a unit through its checkpoint (tag: this evaluation). A checkpoint of the same
    // sweep of the same case (a killed run rerun) is resumed; one of anything else is replaced.
    if (o.checkpoint_dir.empty()) throw std::logic_error("run_case_dynamics: a runner needs a checkpoint directory");
    sw.checkpoint_dir = (std::filesystem::path(o.checkpoint_dir) / tag).string();
    sw.identity = {{"case_hash", c.hash}, {"condition", condition}, {"outputs", o.outputs},
                   {"steps_per_period", sim.steps_per_mesh_period}, {"tables_set", set_dir}};
    sw.runner = runner;
    const std::string settings = (std::filesystem::path(sw.checkpoint_dir) / "sweep_settings.json").string();
    if (writes && std::filesystem::exists(settings)) {
      try {
        sw.resume = read_json_file(settings) == gear_dyn::sweep_settings_json(sw);
      } catch (const std::exception&) {
        sw.resume = false;  // unreadable: replaced
      }
    }
  }
  const gear_dyn::SweepSystemFactory factory =
      gear_dyn::simulation_factory(std::make_shared<const gear_dyn::Case>(c), sim, o.outputs);
  const gear_dyn::SweepResult res = gear_dyn::run_sweeps(factory, {condition}, sw, nullptr);
  DynamicsSummary d;
  if (!runner || runner->assembles()) {
    if (res.segments.empty()) throw ComputationError("the sweep produced no segment");
    d = summarise_sweep(res.segments.front(), o.outputs, sw.step_rpm, o.operating_from_rpm, o.operating_to_rpm);
    d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (runner) {  // every process continues with the assembling process's value, exactly
    std::string text = runner->assembles() ? dynamics_exact_json(d).dump() : std::string();
    runner->share(text);
    if (!runner->assembles()) d = dynamics_from_exact_json(Json::parse(text));
  }
  return d;
}

}  // namespace bullgear::design
