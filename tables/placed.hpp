#pragma once
// Tables whose load rows are work units placed by a UnitRunner (dist/: MPI ranks with dynamic
// scheduling, one shard of N, a merge; docs/scale-out.md). A row is the natural unit: its points are
// warm-started along the row only, so a row's numbers do not depend on which process solved it or
// on the other rows. Every row is computed into its own checkpoint file wherever it runs; the
// assembling process then reads every row back (as a resumed run would) and writes the table, so the
// table is the serial run's table whatever the rank or shard count (apart from its created_utc).
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "common/unit_runner.hpp"
#include "tables/generate.hpp"

namespace bullgear::tables {

struct PlacedTable {
  TableRequest request;
  std::string path;  // the table file (generate_table's: output_path, or table_path(output_dir, request))
};

// The checkpoint file of one row: <checkpoint_dir>/<table file name>.row_<row>.json.
std::string table_row_file(const std::string& checkpoint_dir, const std::string& table_path, int row);

// Reuses every table whose file has the request's input hash (no units), then runs the rows of the
// others as units "table <bearing> row <j>" through `runner` (`options.threads` at a time in this
// process); a row whose checkpoint file holds this table's row is kept, not recomputed (a killed run
// resumes, with any rank count). If the runner assembles, every table is written from its row files
// (then removed) and the results are returned; otherwise (an MPI worker, a shard) the results carry
// only the reused tables and the request's hash. With !runner.may_compute() (bullgear merge) a
// missing row is an InputError naming it. Throws Interrupted after SIGINT/SIGTERM (finished rows are
// checkpointed). `progress` (may be null) is handed to the runner.
std::vector<GenerateResult> generate_tables_placed(const std::vector<PlacedTable>& tables, const GenerateOptions& options,
                                                   UnitRunner& runner, const std::string& checkpoint_dir,
                                                   Progress* progress = nullptr);

}  // namespace bullgear::tables
