#include "tools/bullgear/placement.hpp"

#include <filesystem>

#include "dist/local_runner.hpp"
#include "dist/placement.hpp"

namespace bullgear::cli {

void declare_shard_option(Options& opt) {
  opt.value("shard", "K/N", "", "",
            "run only shard K of N (K = 1..N) of the work units and write them with a manifest into --out; "
            "`bullgear merge` combines the N shard directories into the single-run result (docs/scale-out.md)");
}

Placement::Placement(const Options& opt) {
  if (opt.given("shard")) shard_ = dist::parse_shard("--shard", opt.str("shard"));
  if (shard_.active() || dist::ranks() > 1 || dist::merge_mode()) runner_ = dist::make_runner(shard_);
}

void Placement::finish_shard(const std::string& out_dir, const std::string& command, const std::vector<std::string>& args) const {
  if (!shard_.active()) return;
  dist::write_shard_manifest(out_dir, command, args, static_cast<const dist::ShardRunner&>(*runner_));
}

UnitRunner* Placement::runner_resuming(const std::string& dir, const std::string& marker) {
  if (runner_) return runner_.get();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return nullptr;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().filename().string().find(marker) != std::string::npos) {
      if (!local_) local_ = std::make_unique<dist::LocalRunner>();
      return local_.get();
    }
  return nullptr;
}

std::string Placement::describe() const {
  if (shard_.active()) return "shard " + std::to_string(shard_.index) + "/" + std::to_string(shard_.count);
  return "MPI rank " + std::to_string(dist::rank()) + " of " + std::to_string(dist::ranks());
}

}  // namespace bullgear::cli
