// Sector grid and pad film shapes (docs/model-thrust.md, "Film").
#include "bearing_fd/thrust_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/units.hpp"

namespace bullgear::bearing_fd::thrust_detail {

namespace {
// Faces of `cells` cells on [a, b]: x(xi) = xi - alpha sin(2 pi xi) / (2 pi), so the cells at both
// ends are (1 - alpha) / (1 + alpha) times the central ones: the steep pressure gradients at the
// p = 0 edges (and at geometric breaks) get finer cells. The map is smooth: order 2 is kept.
void stretched(double a, double b, int cells, double alpha, std::vector<double>& out) {
  for (int k = 1; k <= cells; ++k) {
    const double xi = static_cast<double>(k) / cells;
    out.push_back(k == cells ? b : a + (b - a) * (xi - alpha * std::sin(2.0 * kPi * xi) / (2.0 * kPi)));
  }
}
}  // namespace


std::vector<double> segmented_faces(const std::vector<double>& breaks, int cells, double alpha) {
  const int segs = static_cast<int>(breaks.size()) - 1;
  const double total = breaks.back() - breaks.front();
  std::vector<int> count(segs, 1);
  std::vector<double> remainder(segs, 0.0);
  int used = segs;
  for (int s = 0; s < segs; ++s) {
    const double ideal = cells * (breaks[s + 1] - breaks[s]) / total;
    const int whole = std::max(1, static_cast<int>(std::floor(ideal)));
    count[s] = whole;
    remainder[s] = ideal - whole;
  }
  used = std::accumulate(count.begin(), count.end(), 0);
  while (used < cells) {  // hand out the rest by largest remainder
    const int s = static_cast<int>(std::max_element(remainder.begin(), remainder.end()) - remainder.begin());
    ++count[s];
    remainder[s] -= 1.0;
    ++used;
  }
  std::vector<double> faces{breaks.front()};
  for (int s = 0; s < segs; ++s) stretched(breaks[s], breaks[s + 1], count[s], alpha, faces);
  return faces;
}

SectorGrid make_grid(const ThrustBearing& b, int n_r, int n_theta, double alpha) {
  const double theta0 = deg_to_rad(b.pad_angle_deg);
  const double ri = b.inner_radius_m / b.outer_radius_m;
  std::vector<double> tb{0.0}, rb{ri};
  if (b.kind == ThrustKind::taper_land) {
    if (b.taper_fraction < 1.0) tb.push_back(b.taper_fraction * theta0);
    if (b.inner_seal_lip_width_m > 0.0) rb.push_back((b.inner_radius_m + b.inner_seal_lip_width_m) / b.outer_radius_m);
    if (b.outer_seal_lip_width_m > 0.0) rb.push_back(1.0 - b.outer_seal_lip_width_m / b.outer_radius_m);
  }
  tb.push_back(theta0);
  rb.push_back(1.0);
  SectorGrid g;
  g.theta_f = segmented_faces(tb, std::max(n_theta, static_cast<int>(tb.size()) - 1), alpha);
  g.r_f = segmented_faces(rb, std::max(n_r, static_cast<int>(rb.size()) - 1), alpha);
  g.n_theta = static_cast<int>(g.theta_f.size()) - 1;
  g.n_r = static_cast<int>(g.r_f.size()) - 1;
  for (int i = 0; i < g.n_theta; ++i) g.theta_c.push_back(0.5 * (g.theta_f[i] + g.theta_f[i + 1]));
  for (int j = 0; j < g.n_r; ++j) g.r_c.push_back(0.5 * (g.r_f[j] + g.r_f[j + 1]));
  return g;
}

PadFilm make_film(const ThrustBearing& b, const ThrustPadPosition& position) {
  PadFilm f;
  f.kind = b.kind;
  const double hs = position.film_thickness_m, ro = b.outer_radius_m;
  const double theta0 = deg_to_rad(b.pad_angle_deg);
  if (b.kind == ThrustKind::tilting_pad) {
    f.q = {1.0, position.pitch_rad * ro / hs, position.roll_rad * ro / hs};
    f.theta_p = b.pivot_angle_fraction * theta0;
    f.r_p = b.pivot_radius_m / ro;
  } else {
    f.q = {1.0, 0.0, 0.0};
    f.depth = b.taper_depth_m / hs;
    f.theta_taper = b.taper_fraction * theta0;
    f.r_lip_inner = (b.inner_radius_m + b.inner_seal_lip_width_m) / ro;
    f.r_lip_outer = 1.0 - b.outer_seal_lip_width_m / ro;
  }
  return f;
}

bool ModeTrig::find(double t, double& s, double& c, std::size_t& hint) const {
  std::size_t i = hint;
  if (!(i < theta.size() && theta[i] == t)) {
    if (i + 1 < theta.size() && theta[i + 1] == t) i += 1;
    else if (i + 2 < theta.size() && theta[i + 2] == t) i += 2;
    else {
      const auto it = std::lower_bound(theta.begin(), theta.end(), t);
      if (it == theta.end() || *it != t) return false;
      i = static_cast<std::size_t>(it - theta.begin());
    }
  }
  hint = i;
  s = sin_pt[i];
  c = cos_tp[i];
  return true;
}

std::shared_ptr<const ModeTrig> make_mode_trig(const SectorGrid& g, double theta_p) {
  auto m = std::make_shared<ModeTrig>();
  m->theta = g.theta_f;
  m->theta.insert(m->theta.end(), g.theta_c.begin(), g.theta_c.end());
  std::sort(m->theta.begin(), m->theta.end());
  m->theta.erase(std::unique(m->theta.begin(), m->theta.end()), m->theta.end());
  for (double t : m->theta) {
    m->sin_pt.push_back(std::sin(theta_p - t));
    m->cos_tp.push_back(std::cos(t - theta_p));
  }
  return m;
}

double PadFilm::phi(int k, double theta, double r) const {
  if (k == 0) return 1.0;
  double s = 0.0, c = 0.0;
  if (trig && trig->find(theta, s, c, trig_hint)) return k == 1 ? r * s : r * c - r_p;
  switch (k) {
    case 1: return r * std::sin(theta_p - theta);
    default: return r * std::cos(theta - theta_p) - r_p;
  }
}

double PadFilm::h(double theta, double r) const {
  if (kind == ThrustKind::tilting_pad) {
    double s = 0.0, c = 0.0;
    if (trig && trig->find(theta, s, c, trig_hint)) return q[0] + q[1] * (r * s) + q[2] * (r * c - r_p);
    return q[0] + q[1] * phi(1, theta, r) + q[2] * phi(2, theta, r);
  }
  if (r < r_lip_inner || r > r_lip_outer || theta >= theta_taper) return q[0];
  return q[0] + depth * (1.0 - theta / theta_taper);
}

}  // namespace bullgear::bearing_fd::thrust_detail
