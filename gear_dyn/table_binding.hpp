#pragma once
// How the runtime finds and binds bearing tables: which tables a case needs (operating ranges) and
// the table-backed coefficient source of one bearing.
#include <map>
#include <memory>
#include <string>

#include "gear_dyn/case.hpp"
#include "gear_dyn/coefficient_source.hpp"
#include "gear_dyn/simulation.hpp"
#include "tables/generate.hpp"

namespace bullgear::gear_dyn {

// Table source for a (non-constant) bearing of the case, read from tables_dir. Throws InputError
// naming the bearing and the expected file if the table is missing or does not cover the case.
std::shared_ptr<CoefficientSource> make_table_source(const Case& c, const BearingSpec& b, const std::string& tables_dir,
                                                     int spin_sign, bool clamp);

// What binding the tables of one case needs only once: bearing_operating_ranges(c, false) (a
// build_system per condition, i.e. the mesh stiffness integrals) and each table file read and
// checked once. A Simulation binds up to 15 sources from 6 files; without this every source
// rebuilt the system and re-parsed its file (docs/performance/reproduce.md). One per case and
// tables_dir; the sources made with it are the same as those of make_table_source above.
struct TableBindingCache {
  bool have_ranges = false;
  std::vector<BearingOperatingRange> ranges;
  std::map<std::string, std::shared_ptr<const tables::Table>> tables;  // by path, read and checked
};
std::shared_ptr<CoefficientSource> make_table_source(const Case& c, const BearingSpec& b, const std::string& tables_dir,
                                                     int spin_sign, bool clamp, TableBindingCache& cache);

// The table file name stem of a bearing definition: its "name" plus 8 hex digits of the hash of its
// canonical JSON, so that a what-if variant of a bearing never collides with the original's table.
std::string table_name(const Json& bearing_definition);
// The tables a case needs (one per distinct bearing definition; ranges of bearing_operating_ranges),
// for `bullgear tables --case`. The runtime looks for table_path(tables_dir, request).
std::vector<tables::TableRequest> table_requests(const Case& c);

}  // namespace bullgear::gear_dyn
