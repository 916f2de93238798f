// Table-backed coefficient source (compiled once tables/lookup has its implementation).
#include "gear_dyn/coefficient_source.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace bullgear::gear_dyn {

TableSource::TableSource(std::shared_ptr<const tables::TableLookup> table, bool journal, int spin_sign)
    : table_(std::move(table)), journal_(journal), spin_sign_(spin_sign >= 0 ? 1 : -1) {}

void TableSource::evaluate(double speed_rpm, double load_n, double load_angle_rad, BearingCoefficients& out) const {
  OperatingPoint p;
  p.speed_rpm = speed_rpm;
  p.load_n = load_n;
  p.load_angle_rad = load_angle_rad;
  evaluate_at(p, out);
}

void TableSource::evaluate_at(const OperatingPoint& p, BearingCoefficients& out) const {
  tables::CoefficientSet set;
  if (!slice_.owner || std::bit_cast<std::uint64_t>(p.load_n) != std::bit_cast<std::uint64_t>(slice_.load_n))
    table_->prepare_load(p.load_n, slice_);
  table_->evaluate(p.speed_rpm, p.ln_speed, slice_, set);
  if (journal_) {
    if (p.direction_given) {
      tables::load_frame_to_yz(set, p.cos_psi, p.sin_psi, spin_sign_, out.k, out.c);
      return;
    }
    if (std::bit_cast<std::uint64_t>(p.load_angle_rad) != std::bit_cast<std::uint64_t>(psi_)) {  // same bits: same cos, sin
      psi_ = p.load_angle_rad;
      cos_psi_ = std::cos(p.load_angle_rad);
      sin_psi_ = std::sin(p.load_angle_rad);
    }
    tables::load_frame_to_yz(set, cos_psi_, sin_psi_, spin_sign_, out.k, out.c);
  } else {
    out = BearingCoefficients{};
    out.k[0][0] = set.k[0][0];
    out.c[0][0] = set.c[0][0];
  }
}

long TableSource::clamped_count() const { return table_->clamped_count(); }

}  // namespace bullgear::gear_dyn
