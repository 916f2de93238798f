#pragma once
// The seam between the layers that define work units (tables rows, sweep segments, what-if variants)
// and the layer that decides *where* they run (dist/: this process's threads, MPI ranks, one shard of
// N). The lower layers only ever see this interface; dist/ implements it. A unit's result reaches the
// assembling process through its checkpoint files, written with write_unit_file, and the assembly
// always reads it back from there, so a result never depends on where it was computed.
#include <functional>
#include <string>
#include <vector>

namespace bullgear {

class Progress;

class UnitRunner {
 public:
  virtual ~UnitRunner() = default;
  // Runs work(k) for the units of [0, names.size()) this process is given (all of them in process,
  // a dynamic share on an MPI rank, k % N == K for shard K of N), `threads` at a time here. Every
  // participating process calls run with the same names, in the same order (an MPI collective).
  // A unit that throws stops the whole run: the exception (on the assembling process: an error
  // naming the unit) propagates out of run on every process.
  virtual void run(const std::vector<std::string>& names, int threads, const std::function<void(size_t)>& work) = 0;
  // Writes a unit's checkpoint file: atomically here, or sent to the process that writes.
  virtual void write_unit_file(const std::string& path, const std::string& content) = 0;
  // This process owns the output: it prepares checkpoints and (if assembles()) writes results.
  virtual bool writes() const = 0;
  // After run, this process builds the final result from every unit's checkpoint (false: an MPI
  // worker rank, or a shard that publishes only its own units).
  virtual bool assembles() const = 0;
  // false: every unit must already be in the checkpoint (bullgear merge); a missing unit is an error.
  virtual bool may_compute() const { return true; }
  // Where units run on several processes, the runner advances this bar (one step per unit file) and
  // the lower layers are given none.
  virtual void set_progress(Progress* progress) { (void)progress; }
  // After a run: the assembling process's `text` replaces every other participant's (MPI: rank 0
  // sends it to each worker rank), so that a computation every process continues after the run
  // (optimize: the optimiser's next step needs the evaluation's value) continues from the same
  // value everywhere. A collective like run. In one process there is no one to tell.
  virtual void share(std::string& text) { (void)text; }
};

}  // namespace bullgear
