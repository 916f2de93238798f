#pragma once
// Exact (de)serialisation of one what-if variant's result: the unit file of a distributed what-if
// (docs/scale-out.md). Every number round-trips bit for bit (nlohmann writes the shortest decimal
// that reads back to the same double; non-finite values are written as "nan", "inf", "-inf"), and
// angles are stored in radians as computed, so the process that assembles the report gets exactly
// the values the computing process had, wherever the variant ran.
#include <string>

#include "common/json_reader.hpp"
#include "design/whatif.hpp"

namespace bullgear::design {

// `identity` (what defines the run) is stored with the variant and checked on reading.
Json variant_checkpoint_json(const VariantResult& v, const Json& identity);
// InputError naming `source` if the document is not a variant checkpoint of this identity (or its
// checksum does not match).
VariantResult variant_from_checkpoint(const Json& j, const Json& identity, const std::string& source);

// A dynamics summary alone, exactly (the value rank 0 shares with the other ranks after an MPI
// optimize evaluation, docs/scale-out.md).
Json dynamics_exact_json(const DynamicsSummary& d);
DynamicsSummary dynamics_from_exact_json(const Json& j);

// "<dir>/variant_<index, 6 digits>.json"
std::string variant_checkpoint_path(const std::string& dir, int index);

}  // namespace bullgear::design
