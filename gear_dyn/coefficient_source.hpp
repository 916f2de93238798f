#pragma once
// Where a bearing's stiffness and damping come from at run time: constant values, a table lookup at
// the shaft's current speed and the bearing's current load (rotated from the load frame into the
// gear's (y, z) frame), or a table evaluated once ("frozen", the paper's Condition 1).
#include <limits>
#include <memory>
#include <string>

#include "tables/lookup.hpp"

namespace bullgear::gear_dyn {

// Journal: K, C in the gear's (y, z) frame (N/m, N s/m), K_ij = -dF_i/dx_j. Thrust: k[0][0], c[0][0].
struct BearingCoefficients {
  double k[2][2] = {{0, 0}, {0, 0}};
  double c[2][2] = {{0, 0}, {0, 0}};
};

// Where a source is evaluated, for a caller that has more than evaluate() takes: ln_speed =
// std::log(speed_rpm) computed once for all sources of a shaft (NaN: not given), and the load
// direction as (cos, sin) = (F_y, F_z) / |F| instead of an angle (direction_given; the instantaneous
// load, docs/performance/dynamics.md), which saves an atan2 and a sincos per journal.
struct OperatingPoint {
  double speed_rpm = 0.0;
  double ln_speed = std::numeric_limits<double>::quiet_NaN();
  double load_n = 0.0;
  double load_angle_rad = 0.0;       // used when !direction_given
  bool direction_given = false;
  double cos_psi = 1.0, sin_psi = 0.0;  // used when direction_given
};

class CoefficientSource {
 public:
  virtual ~CoefficientSource() = default;
  // true: evaluate() always returns the same values (the integrator then skips re-factorisation).
  virtual bool is_constant() const = 0;
  // speed_rpm: shaft speed; load_n: static load magnitude; load_angle_rad: its direction from +y to +z.
  virtual void evaluate(double speed_rpm, double load_n, double load_angle_rad, BearingCoefficients& out) const = 0;
  virtual long clamped_count() const { return 0; }
  // The same at an OperatingPoint. Default: evaluate() with the angle (atan2 of a given direction).
  virtual void evaluate_at(const OperatingPoint& p, BearingCoefficients& out) const;
};

class ConstantSource final : public CoefficientSource {
 public:
  explicit ConstantSource(const BearingCoefficients& c) : c_(c) {}
  bool is_constant() const override { return true; }
  void evaluate(double, double, double, BearingCoefficients& out) const override { out = c_; }
  void evaluate_at(const OperatingPoint&, BearingCoefficients& out) const override { out = c_; }

 private:
  BearingCoefficients c_;
};

// Table lookup at every call. journal: rotates with tables::load_frame_to_yz(psi, spin_sign).
// Keeps the located load (tables::TableLookup::LoadSlice) and cos/sin of the load angle while they
// stay the same (the static load does; the values are identical either way): one source per
// simulation, not to be shared between threads.
class TableSource final : public CoefficientSource {
 public:
  TableSource(std::shared_ptr<const tables::TableLookup> table, bool journal, int spin_sign);
  bool is_constant() const override { return false; }
  void evaluate(double speed_rpm, double load_n, double load_angle_rad, BearingCoefficients& out) const override;
  // ln_speed, when given, is used as the table's log speed (the same bits as its own std::log, so the
  // same values); a given direction is rotated with directly (differs from cos(atan2) in the last bits).
  void evaluate_at(const OperatingPoint& p, BearingCoefficients& out) const override;
  long clamped_count() const override;

 private:
  std::shared_ptr<const tables::TableLookup> table_;
  bool journal_;
  int spin_sign_;
  mutable tables::TableLookup::LoadSlice slice_;
  mutable double psi_ = std::numeric_limits<double>::quiet_NaN(), cos_psi_ = 1.0, sin_psi_ = 0.0;
};

// Evaluates `inner` once at (speed_rpm, load, angle) and returns that value ever after.
class FrozenSource final : public CoefficientSource {
 public:
  FrozenSource(const CoefficientSource& inner, double speed_rpm, double load_n, double load_angle_rad);
  bool is_constant() const override { return true; }
  void evaluate(double, double, double, BearingCoefficients& out) const override { out = c_; }
  void evaluate_at(const OperatingPoint&, BearingCoefficients& out) const override { out = c_; }

 private:
  BearingCoefficients c_;
};

}  // namespace bullgear::gear_dyn
