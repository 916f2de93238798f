#pragma once
// Table generation: drives the journal or thrust solver over a (speed, load) grid, in parallel,
// warm-starting each equilibrium from its neighbour, with caching by input hash, an atomic final
// write, and resumption of an interrupted run (docs/tables.md).
#include <functional>
#include <string>
#include <vector>

#include "bearing_fd/journal.hpp"
#include "bearing_fd/thrust.hpp"
#include "common/json_reader.hpp"
#include "tables/format.hpp"

namespace bullgear::tables {

struct TableRequest {
  std::string name;  // bearing name: names the table file (table_path)
  Json bearing;      // bearing specification object ("type": "journal" | "thrust")
  double speed_min_rpm = 0.0, speed_max_rpm = 0.0;
  double load_min_n = 0.0, load_max_n = 0.0;  // journal: radial load magnitude; thrust: axial load
  int n_speed = 0, n_load = 0;  // 0 = default density (default_count)
};

// Default density: kDefaultPointsPerDecade geometric steps per decade on each axis, at least
// kMinimumPoints points. Chosen by measurement (docs/validation/tables.md): with it the mid-cell
// interpolation error of all eight journal coefficients stays below 0.5 %.
inline constexpr double kDefaultPointsPerDecade = 12.0;
inline constexpr int kMinimumPoints = 4;
int default_count(double from, double to);
// Geometric axis from..to with n points (exact end points).
std::vector<double> geometric_axis(double from, double to, int n);

struct GenerateOptions {
  int threads = 0;           // 0 = all cores (std::thread::hardware_concurrency)
  bool quiet = false;        // no progress bar
  std::string output_dir;    // table written to table_path(output_dir, request) ...
  std::string output_path;   // ... unless this is set (exact file)
  bearing_fd::JournalOptions journal;
  bearing_fd::ThrustOptions thrust;
  // Called after every solved point, concurrently from the worker threads (so it must be
  // thread-safe): a caller's own progress display or cancellation. An exception thrown here stops
  // the workers after their current row and is rethrown by generate_table / compute_table (finished
  // rows stay in the sidecar, so the next run resumes). Empty: not called.
  std::function<void()> on_point;
  // "" when valid, else "field: problem" (common/validate.hpp): threads [0, 1024], and the solver
  // options' own validate() as "journal.<field>" / "thrust.<field>". resolve_request (and so
  // generate_table, compute_table) throws it as InputError before anything is solved.
  std::string validate() const;
};

struct GenerateResult {
  std::string path;
  bool reused = false;    // an existing table with the same input hash was kept (no solve)
  bool resumed = false;   // finished rows were taken from an interrupted run's sidecar
  int resumed_rows = 0;
  int points = 0;
  int non_converged = 0;
  double seconds = 0.0;
  std::string input_hash;
  std::vector<std::string> warnings;  // e.g. a corrupt sidecar that was ignored (its rows recomputed)
};

// <dir>/<name>.table.json (name sanitised to [A-Za-z0-9_.-]).
std::string table_path(const std::string& dir, const TableRequest& request);
// The sidecar holding the finished rows of an unfinished generation.
std::string partial_path(const std::string& table_file);

// The solver options as stored in the table (and hashed).
Json journal_options_json(const bearing_fd::JournalOptions& o);
Json thrust_options_json(const bearing_fd::ThrustOptions& o);

// Validates the request (InputError naming the field), resolves the axes and the input hash.
struct ResolvedRequest {
  BearingKind kind = BearingKind::journal;
  std::string bearing_name;
  std::vector<double> speed_rpm, load_n;
  Json solver_options;
  std::string input_hash;
  std::vector<std::string> warnings;  // e.g. a corrupt sidecar that was ignored (its rows recomputed)
};
ResolvedRequest resolve_request(const TableRequest& request, const GenerateOptions& options);

// Reuses, resumes or computes the table. Throws InputError for a bad request; a point that does not
// converge is recorded as such (converged = false) and counted, never hidden.
GenerateResult generate_table(const TableRequest& request, const GenerateOptions& options);

// One load row as a work unit of its own (tables/placed.hpp, docs/scale-out.md): the row solved
// exactly as generate_table solves it (warm-started along the row only, so a row does not depend on
// the others) and returned as a self-contained, checksummed document (every number in shortest
// round-trip form), and the inverse: fills row `row` of t (an empty_table_for of the same request)
// from such a document; false if it is unreadable or of another table (input hash) or row.
Json compute_table_row(const TableRequest& request, const GenerateOptions& options, const ResolvedRequest& r, int row);
bool restore_table_row(const Json& unit, const std::string& source, int row, Table& t);
// The table of a resolved request with every point unset (its axes, options and input hash set).
Table empty_table_for(const ResolvedRequest& r, const TableRequest& request);

// Computes the table in memory (no files; threads as in options). Exposed for tests and benchmarks.
Table compute_table(const TableRequest& request, const GenerateOptions& options);

}  // namespace bullgear::tables
