#pragma once
// Where a command's units run, as the CLI sees it (docs/scale-out.md): --shard K/N, an MPI run, a
// merge, or this process. The commands stay as they were for a plain run (runner() is null: the
// libraries use their own threads); otherwise they hand runner() to the library and ask writes() /
// assembles() before they lock, write or report anything.
#include <memory>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "common/unit_runner.hpp"
#include "dist/shard.hpp"
#include "tools/bullgear/options.hpp"

namespace bullgear::cli {

// Declares --shard K/N.
void declare_shard_option(Options& opt);

class Placement {
 public:
  explicit Placement(const Options& opt);  // reads --shard; InputError under MPI with --shard
  UnitRunner* runner() const { return runner_.get(); }
  // runner(), or in a plain run an in-process runner if `dir` holds a unit file whose name contains
  // `marker` (a distributed run killed mid-way left it): a rerun with any process count, one included,
  // then keeps those units instead of recomputing them. Null if neither.
  UnitRunner* runner_resuming(const std::string& dir, const std::string& marker);
  bool writes() const { return !runner_ || runner_->writes(); }      // locks, checkpoints, results
  bool assembles() const { return !runner_ || runner_->assembles(); }  // final results and report
  bool quiet() const { return !writes(); }                           // MPI workers show nothing
  bool sharded() const { return shard_.active(); }
  void attach(Progress& progress) const {
    if (runner_) runner_->set_progress(&progress);
  }
  // A shard's manifest, after its units are published (no-op otherwise).
  void finish_shard(const std::string& out_dir, const std::string& command, const std::vector<std::string>& args) const;
  // The stderr line of a shard or worker that does not assemble.
  std::string describe() const;

 private:
  dist::ShardSpec shard_;
  std::unique_ptr<UnitRunner> runner_;
  std::unique_ptr<UnitRunner> local_;
};

}  // namespace bullgear::cli
