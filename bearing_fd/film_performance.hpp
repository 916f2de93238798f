#pragma once
// Performance integrals of one discrete Reynolds film (shared by the journal and thrust solvers):
// shear power, viscous dissipation, and the flows through the four sides of the grid, with a
// film-fraction model for the shear in cavitated cells. Model and sign conventions:
// docs/validation/performance.md and docs/model.md ("Performance outputs").
//
// Everything is in the nondimensional units of the caller's Reynolds problem M p = s
// (reynolds_fv.hpp): the flux eastward through a direction-1 face f is
//     F_f = couette_face[f] - g1_f (p_east - p_west)           (p = 0 beyond a boundary face)
// and through a direction-2 face  F_f = -g2_f (p_north - p_south); then M p - s is the net outflow
// of a cell, so that the caller's scale factor turns F into a volume flow.
//
// Cavitated cells (p = 0 by complementarity): the oil there is a striated film carried by the
// runner alone (Couette transport, no pressure flow between cavitated cells). The flow entering such
// a cell (from its upstream neighbour and from pressurised neighbours across direction-2 faces) is
// passed on downstream, capped at the full-film Couette flux; its film fraction is that flow over
// the full-film Couette flux at the cell centre (at most 1). In 1-D this is the classic
// gamma = h_rupture / h of a Reynolds-condition rupture. The Couette shear of a cavitated cell is
// scaled by the fraction (the gas striations carry no shear); its pressure-flow shear is zero.
#include <Eigen/Core>
#include <vector>

#include "bearing_fd/reynolds_fv.hpp"

namespace bullgear::bearing_fd::detail {

struct FilmPerformanceInput {
  const FvGrid* grid = nullptr;
  const FvCoefficients* coefficients = nullptr;  // g1, g2 (source and fixed unused)
  const Eigen::VectorXd* pressure = nullptr;     // >= 0; nodes with p <= 0 are taken as cavitated
  // Full-film Couette flux through each direction-1 face, (n1 + 1) * n2, same indexing as g1.
  const std::vector<double>* couette_face = nullptr;
  // Couette shear power of each cell at full film (nondimensional), n1 * n2.
  const std::vector<double>* couette_cell_power = nullptr;
  // true: cavitated cells sheared as a full film (the film fraction is still reported) - the
  // convention that reproduces Raimondi & Boyd's friction variable (docs/validation/performance.md).
  bool full_film_shear = false;
};

struct FilmPerformance {
  double couette_power = 0.0;     // sum of film fraction * couette_cell_power
  double pressure_flow_work = 0.0;  // sum over direction-1 faces of couette_face * (p_east - p_west)
  double pressure_dissipation = 0.0;  // sum over all faces of g (dp)^2 (boundary faces: p - 0)
  // Flows (same units as F): into the grid through face 0 of direction 1 (leading edge; 0 when
  // periodic), out through face n1 (trailing edge), out through direction-2 faces 0 and n2.
  double leading_edge_inflow = 0.0;
  double trailing_edge_outflow = 0.0;
  double side_outflow_low = 0.0;
  double side_outflow_high = 0.0;
  int cavitated_nodes = 0;
  Eigen::VectorXd film_fraction;  // per node, 1 where pressurised
  // Per node: the flow a cavitated cell passes on through its direction-1 face downstream (the
  // striated film's Couette transport above); 0 on pressurised nodes. The thd energy equation
  // convects with it (thd_energy.hpp).
  Eigen::VectorXd carried_outflow;
};

// The discrete identity pressure_flow_work = pressure_dissipation holds to the complementarity
// residual of the Reynolds solution (summation by parts: sum_f F_f dp_f = -sum_P p_P (M p - s)_P).
FilmPerformance film_performance(const FilmPerformanceInput& in);

}  // namespace bullgear::bearing_fd::detail
