#pragma once
// Every solver option as JSON, field by field: the identity of a bearing table (tables/format.hpp,
// input_hash) is made from these, so anything that can change a coefficient is part of the hash.
// A field added to JournalOptions or ThrustOptions must be added here; the test
// "solver options: every field is serialised" (tests/bearing_fd/test_options_json.cpp) counts the
// struct's fields and fails until it is. A field added later may be written only when it differs
// from its default (JournalOptions::factorization), so that the hash of existing tables is kept.
#include <cstddef>

#include "bearing_fd/journal.hpp"
#include "bearing_fd/thrust.hpp"
#include "common/json_reader.hpp"

namespace bullgear::bearing_fd {

Json to_json(const JournalOptions& o);
Json to_json(const ThrustOptions& o);
const char* cavitation_text(Cavitation c);  // "none" | "half_sommerfeld" | "reynolds"
const char* factorization_text(FvFactorization f);  // "umfpack" | "banded_cholesky" | "cholmod"

// Number of fields of an aggregate (C++20: the largest N for which T{x1, ..., xN} compiles), used by
// the test above to detect a field that to_json does not know about.
namespace detail {
struct AnyField {
  template <class T>
  operator T() const;  // never defined: only used in unevaluated requires-expressions
};
template <class T, class... A>
constexpr std::size_t aggregate_field_count() {
  if constexpr (requires { T{A{}..., AnyField{}}; })
    return aggregate_field_count<T, A..., AnyField>();
  else
    return sizeof...(A);
}
}  // namespace detail

}  // namespace bullgear::bearing_fd
