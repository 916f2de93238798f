// Shear power, dissipation, flows and cavitated film fraction of a discrete film (film_performance.hpp).
#include "bearing_fd/film_performance.hpp"

#include <algorithm>
#include <stdexcept>

namespace bullgear::bearing_fd::detail {

FilmPerformance film_performance(const FilmPerformanceInput& in) {
  if (in.grid == nullptr || in.coefficients == nullptr || in.pressure == nullptr || in.couette_face == nullptr ||
      in.couette_cell_power == nullptr)
    throw std::invalid_argument("film_performance: missing input");
  const FvGrid& g = *in.grid;
  const FvCoefficients& c = *in.coefficients;
  const Eigen::VectorXd& p = *in.pressure;
  const std::vector<double>& cf = *in.couette_face;
  const std::vector<double>& cw = *in.couette_cell_power;
  const int n1 = g.n1, n2 = g.n2;
  const auto face1 = [&](int f, int j) { return static_cast<std::size_t>(f + (n1 + 1) * j); };
  const auto face2 = [&](int i, int f) { return static_cast<std::size_t>(i + n1 * f); };
  if (p.size() != g.nodes() || cf.size() != face1(0, n2) || cw.size() != static_cast<std::size_t>(g.nodes()) ||
      c.g1.size() != cf.size() || c.g2.size() != face2(0, n2 + 1))
    throw std::invalid_argument("film_performance: array sizes do not match the grid");
  auto pr = [&](int i, int j) { return p[g.index(i, j)]; };
  auto film = [&](int i, int j) { return pr(i, j) > 0.0; };

  FilmPerformance out;
  out.film_fraction = Eigen::VectorXd::Ones(g.nodes());
  out.carried_outflow = Eigen::VectorXd::Zero(g.nodes());

  // Direction-1 faces: pressure work, dissipation, leading/trailing edge flows.
  for (int j = 0; j < n2; ++j)
    for (int f = 0; f <= n1; ++f) {
      if (g.periodic1 && f == n1) continue;  // face n1 is face 0
      const int w = f > 0 ? f - 1 : (g.periodic1 ? n1 - 1 : -1);
      const int e = f < n1 ? f : -1;
      const double pw = w >= 0 ? pr(w, j) : 0.0, pe = e >= 0 ? pr(e, j) : 0.0;
      const double dp = pe - pw, gf = c.g1[face1(f, j)];
      out.pressure_flow_work += cf[face1(f, j)] * dp;
      out.pressure_dissipation += gf * dp * dp;
      const double flux = cf[face1(f, j)] - gf * dp;
      if (!g.periodic1 && f == 0) out.leading_edge_inflow += flux;
    }
  // Direction-2 faces (outward flows: g * p of the node next to a boundary face).
  for (int f = 0; f <= n2; ++f)
    for (int i = 0; i < n1; ++i) {
      const double ps = f > 0 ? pr(i, f - 1) : 0.0, pn = f < n2 ? pr(i, f) : 0.0;
      const double gf = c.g2[face2(i, f)], dp = pn - ps;
      out.pressure_dissipation += gf * dp * dp;
      if (f == 0) out.side_outflow_low += gf * pn;
      if (f == n2) out.side_outflow_high += gf * ps;
    }

  // Film fraction of cavitated cells by Couette transport along direction 1, row by row, starting
  // just downstream of the last pressurised node (periodic) or at the leading edge.
  for (int j = 0; j < n2; ++j) {
    int start = 0, passes = 1;
    double carried = -1.0;  // flow leaving the previous cell if cavitated; < 0: previous pressurised
    if (g.periodic1) {
      int last = -1;
      for (int i = 0; i < n1; ++i)
        if (film(i, j)) last = i;
      if (last >= 0) {
        start = last + 1;
      } else {  // fully cavitated ring: no upstream film; two passes from a full film at face 0
        passes = 2;
        carried = cf[face1(0, j)];
      }
    }
    for (int step = 0; step < passes * n1; ++step) {
      const int i = g.periodic1 ? (start + step) % n1 : step;
      if (film(i, j)) {
        carried = -1.0;
        continue;
      }
      const int fw = i, fe = (g.periodic1 && i == n1 - 1) ? 0 : i + 1;
      double inflow = carried;
      if (inflow < 0.0) {  // upstream pressurised (or the leading edge, p = 0 beyond it)
        const int w = i > 0 ? i - 1 : (g.periodic1 ? n1 - 1 : -1);
        inflow = cf[face1(fw, j)] + c.g1[face1(fw, j)] * (w >= 0 ? pr(w, j) : 0.0);
      }
      if (j > 0 && film(i, j - 1)) inflow += c.g2[face2(i, j)] * pr(i, j - 1);
      if (j < n2 - 1 && film(i, j + 1)) inflow += c.g2[face2(i, j + 1)] * pr(i, j + 1);
      const double ce = cf[face1(fe, j)];
      const double full = 0.5 * (cf[face1(fw, j)] + ce);
      out.film_fraction[g.index(i, j)] = full > 0.0 ? std::clamp(inflow / full, 0.0, 1.0) : 1.0;
      carried = std::clamp(inflow, 0.0, std::max(ce, 0.0));
      out.carried_outflow[g.index(i, j)] = carried;
    }
    if (!g.periodic1)  // a cavitated trailing cell passes on what it carries, not a full film
      out.trailing_edge_outflow +=
          film(n1 - 1, j) ? cf[face1(n1, j)] + c.g1[face1(n1, j)] * pr(n1 - 1, j) : carried;
  }
  for (int k = 0; k < g.nodes(); ++k) {
    if (!(p[k] > 0.0)) ++out.cavitated_nodes;
    out.couette_power += (in.full_film_shear ? 1.0 : out.film_fraction[k]) * cw[static_cast<std::size_t>(k)];
  }
  return out;
}

}  // namespace bullgear::bearing_fd::detail
