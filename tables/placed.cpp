#include "tables/placed.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/input_error.hpp"
#include "common/interrupt.hpp"
#include "common/json_reader.hpp"

namespace bullgear::tables {

namespace fs = std::filesystem;

std::string table_row_file(const std::string& checkpoint_dir, const std::string& table_path, int row) {
  return (fs::path(checkpoint_dir) / (fs::path(table_path).filename().string() + ".row_" + std::to_string(row) + ".json"))
      .string();
}

namespace {

// Row `row` of t from its checkpoint file; false if the file is absent or not this table's row.
bool restore_row_file(const std::string& file, int row, Table& t) {
  if (!fs::exists(file)) return false;
  try {
    return restore_table_row(read_json_file(file), file, row, t);
  } catch (const std::exception&) {
    return false;  // unreadable: recomputed (it is only a cache of our own work)
  }
}

}  // namespace

std::vector<GenerateResult> generate_tables_placed(const std::vector<PlacedTable>& tables, const GenerateOptions& options,
                                                   UnitRunner& runner, const std::string& checkpoint_dir,
                                                   Progress* progress) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<GenerateResult> results(tables.size());
  std::vector<ResolvedRequest> resolved(tables.size());
  struct Unit {
    size_t table;
    int row;
  };
  std::vector<Unit> units;
  std::vector<std::string> names;
  // The unit list must be the same on every rank (the runner's collective): it depends only on the
  // requests and on the finished table files, which nothing writes before every rank has listed its
  // units (rank 0 writes tables only after the last worker has stopped asking for units).
  for (size_t i = 0; i < tables.size(); ++i) {
    resolved[i] = resolve_request(tables[i].request, options);
    GenerateResult& res = results[i];
    res.path = tables[i].path;
    res.input_hash = resolved[i].input_hash;
    if (fs::exists(res.path)) {
      try {
        const Table old = read_table(res.path);
        if (old.provenance.input_hash == res.input_hash) {
          res.reused = true;
          res.points = old.points();
          res.non_converged = old.non_converged();
          continue;
        }
      } catch (const InputError&) {
        // unreadable or invalid: recomputed and replaced
      }
    }
    for (int j = 0; j < static_cast<int>(resolved[i].load_n.size()); ++j) {
      units.push_back({i, j});
      names.push_back("table " + resolved[i].bearing_name + " row " + std::to_string(j));
    }
  }
  if (runner.writes() && !units.empty()) ensure_directory(checkpoint_dir);
  // Rows already checkpointed (a killed run): counted by the process that reports, before any runs.
  if (runner.assembles())
    for (const Unit& u : units) {
      Table scratch = empty_table_for(resolved[u.table], tables[u.table].request);
      if (restore_row_file(table_row_file(checkpoint_dir, tables[u.table].path, u.row), u.row, scratch)) {
        results[u.table].resumed = true;
        ++results[u.table].resumed_rows;
      }
    }

  if (runner.may_compute() && !units.empty()) {
    runner.set_progress(progress);
    runner.run(names, options.threads, [&](size_t k) {
      if (interrupt_requested()) return;  // every finished row is checkpointed; reported below
      const Unit& u = units[k];
      const PlacedTable& pt = tables[u.table];
      const std::string file = table_row_file(checkpoint_dir, pt.path, u.row);
      Table scratch = empty_table_for(resolved[u.table], pt.request);
      if (restore_row_file(file, u.row, scratch)) return;  // finished before a kill: kept
      runner.write_unit_file(file, compute_table_row(pt.request, options, resolved[u.table], u.row).dump() + "\n");
    });
    runner.set_progress(nullptr);
    if (interrupt_requested())
      throw Interrupted(interrupt_signal(), "tables interrupted by " + std::string(signal_name(interrupt_signal())) +
                                                "; the finished load rows are checkpointed in " + checkpoint_dir);
  }
  if (!runner.assembles()) return results;

  // Assembly: every row from its file, exactly as a resumed run reads it.
  for (size_t i = 0; i < tables.size(); ++i) {
    if (results[i].reused) continue;
    Table t = empty_table_for(resolved[i], tables[i].request);
    for (int j = 0; j < t.n_load(); ++j) {
      const std::string file = table_row_file(checkpoint_dir, tables[i].path, j);
      if (restore_row_file(file, j, t)) continue;
      const std::string unit = "table " + resolved[i].bearing_name + " row " + std::to_string(j);
      if (!runner.may_compute())
        throw InputError(file, "missing: unit '" + unit + "' is not in the merged checkpoints; rerun its shard");
      throw ComputationError("unit '" + unit + "' left no usable checkpoint file " + file);
    }
    t.provenance.created_utc = utc_now_iso8601();
    write_table(tables[i].path, t);
    for (int j = 0; j < t.n_load(); ++j) {
      std::error_code ec;
      fs::remove(table_row_file(checkpoint_dir, tables[i].path, j), ec);
    }
    results[i].points = t.points();
    results[i].non_converged = t.non_converged();
  }
  for (auto& r : results) r.seconds = elapsed();
  std::error_code ec;
  if (fs::is_directory(checkpoint_dir) && fs::is_empty(checkpoint_dir)) fs::remove(checkpoint_dir, ec);
  return results;
}

}  // namespace bullgear::tables
