#pragma once
// Internal: the sector grid and the film of one pad, in dimensionless form (radii / outer radius,
// films / a reference film h_s). Cell-centred finite volumes; cell faces are placed on every
// geometric break (taper end, seal lips) so that film jumps and kinks sit on faces.
#include <array>
#include <memory>
#include <vector>

#include "bearing_fd/thrust.hpp"

namespace bullgear::bearing_fd::thrust_detail {

struct SectorGrid {
  int n_theta = 0;  // FV direction 1
  int n_r = 0;      // FV direction 2
  std::vector<double> theta_f, theta_c;  // faces (n_theta + 1), centres (n_theta); radians
  std::vector<double> r_f, r_c;          // faces (n_r + 1), centres (n_r); r / outer radius
  int index(int i, int j) const { return i + n_theta * j; }
  double area(int i, int j) const {  // exact sector cell area / r_o^2
    return r_c[j] * (r_f[j + 1] - r_f[j]) * (theta_f[i + 1] - theta_f[i]);
  }
};

// Segment breaks -> faces, cells split over segments in proportion to their length (at least one
// each, largest remainder), inside a segment stretched toward both ends by `alpha` (0: uniform).
std::vector<double> segmented_faces(const std::vector<double>& breaks, int cells, double alpha);

// sin(theta_p - theta) and cos(theta - theta_p) of the tilting-pad mode shapes at the grid's face and
// centre angles, computed once per grid: the film is evaluated at those angles thousands of times per
// point (assembly, derivatives, quadrature), and the values are the very ones std::sin/std::cos give.
struct ModeTrig {
  std::vector<double> theta, sin_pt, cos_tp;  // theta sorted ascending
  // false (and nothing set) for an angle that is not one of the grid's. `hint`: where the last
  // angle was found (the loops walk the grid in order: the next angle is usually one or two on).
  bool find(double t, double& s, double& c, std::size_t& hint) const;
};
std::shared_ptr<const ModeTrig> make_mode_trig(const SectorGrid& g, double theta_p);

// Dimensionless film h/h_s = q0 + q1 phi1 + q2 phi2 (tilting pad) or the taper-land profile.
struct PadFilm {
  ThrustKind kind = ThrustKind::tilting_pad;
  std::array<double, 3> q{1.0, 0.0, 0.0};  // (h, pitch r_o, roll r_o) / h_s
  double theta_p = 0.0, r_p = 0.0;         // pivot (tilting pad)
  double depth = 0.0, theta_taper = 0.0;   // taper depth / h_s, taper end angle
  double r_lip_inner = 0.0, r_lip_outer = 1.0;  // taper only between these radii
  std::shared_ptr<const ModeTrig> trig;         // optional: the grid's angles (same values, no sin/cos)
  mutable std::size_t trig_hint = 0;            // ModeTrig::find's hint (per film copy)
  // Mode shapes phi_k = dh/dq_k.
  double phi(int k, double theta, double r) const;
  double h(double theta, double r) const;
};

SectorGrid make_grid(const ThrustBearing& b, int n_r, int n_theta, double alpha);
// h_s = the pad's reference film (pivot film or land film); position in SI.
PadFilm make_film(const ThrustBearing& b, const ThrustPadPosition& position);

}  // namespace bullgear::bearing_fd::thrust_detail
