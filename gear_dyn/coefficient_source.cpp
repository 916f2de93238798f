#include "gear_dyn/coefficient_source.hpp"

#include <cmath>

namespace bullgear::gear_dyn {

void CoefficientSource::evaluate_at(const OperatingPoint& p, BearingCoefficients& out) const {
  evaluate(p.speed_rpm, p.load_n, p.direction_given ? std::atan2(p.sin_psi, p.cos_psi) : p.load_angle_rad, out);
}

FrozenSource::FrozenSource(const CoefficientSource& inner, double speed_rpm, double load_n, double load_angle_rad) {
  inner.evaluate(speed_rpm, load_n, load_angle_rad, c_);
}

}  // namespace bullgear::gear_dyn
