// The shared finite-volume Reynolds core: discretisation order, the complementarity (cavitation)
// solution, periodic and fixed nodes, UMFPACK against Eigen's SparseLU and the banded Cholesky.
#include <doctest/doctest.h>

#include <Eigen/SparseLU>

#include <cmath>
#include <numbers>

#include "bearing_fd/reynolds_fv.hpp"

namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tests/CMakeLists.txt)

using namespace bullgear::bearing_fd;

namespace {

constexpr double kPi = std::numbers::pi;

// -d/dx(a dp/dx) = f on [0, 1], p(0) = p(1) = 0, as an n x 1 grid (no flux in direction 2).
FvCoefficients line_problem(int n, double (*a)(double), double (*f)(double)) {
  const double dx = 1.0 / n;
  FvCoefficients c;
  c.g1.resize(static_cast<std::size_t>(n + 1));
  for (int f_ = 0; f_ <= n; ++f_) {
    const double x = f_ * dx;
    c.g1[static_cast<std::size_t>(f_)] = a(x) / ((f_ == 0 || f_ == n) ? 0.5 * dx : dx);
  }
  c.g2.assign(static_cast<std::size_t>(2 * n), 0.0);
  c.source.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) c.source[static_cast<std::size_t>(i)] = f((i + 0.5) * dx) * dx;
  return c;
}

double unit(double) { return 1.0; }

// p = sin(pi x) with a = 1 + x: f = -(a p')' = -(pi cos(pi x) (1 + x))' = pi^2 sin(pi x)(1+x) - pi cos(pi x).
double a_lin(double x) { return 1.0 + x; }
double f_sin(double x) { return kPi * kPi * std::sin(kPi * x) * (1.0 + x) - kPi * std::cos(kPi * x); }

// Changes sign: the full-film solution is negative on part of the domain.
double f_mixed(double x) { return std::sin(2.0 * kPi * x) + 0.05; }

// Projected Gauss-Seidel on the LCP: an independent (slow) reference solution.
Eigen::VectorXd projected_gauss_seidel(const Eigen::SparseMatrix<double>& m, const Eigen::VectorXd& s) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> r = m;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(s.size());
  for (int sweep = 0; sweep < 200000; ++sweep) {
    double change = 0.0;
    for (int i = 0; i < r.rows(); ++i) {
      double off = 0.0, diag = 0.0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(r, i); it; ++it) {
        if (it.col() == i)
          diag = it.value();
        else
          off += it.value() * p[it.col()];
      }
      const double v = std::max(0.0, (s[i] - off) / diag);
      change = std::max(change, std::abs(v - p[i]));
      p[i] = v;
    }
    if (change < 1e-15) break;
  }
  return p;
}

double max_error_sine(int n) {
  const FvCoefficients c = line_problem(n, a_lin, f_sin);
  ReynoldsFvSolver solver(FvGrid{n, 1, false});
  Eigen::VectorXd p;
  FvOptions o;
  o.cavitation = Cavitation::none;
  REQUIRE(solver.solve(c, o, p).converged);
  double e = 0.0;
  for (int i = 0; i < n; ++i) e = std::max(e, std::abs(p[i] - std::sin(kPi * (i + 0.5) / n)));
  return e;
}

// 2-D periodic problem on [0,1) x [0,1] (periodic in x, p = 0 at y = 0 and 1) with an anisotropic
// cell (dx != dy): p = sin(pi y)(1 + 0.5 cos(2 pi x)).
double max_error_periodic(int n1, int n2) {
  const double dx = 1.0 / n1, dy = 1.0 / n2;
  FvCoefficients c;
  c.g1.assign(static_cast<std::size_t>((n1 + 1) * n2), dy / dx);
  c.g2.assign(static_cast<std::size_t>(n1 * (n2 + 1)), dx / dy);
  for (int i = 0; i < n1; ++i) {
    c.g2[static_cast<std::size_t>(i)] = dx / (0.5 * dy);
    c.g2[static_cast<std::size_t>(i + n1 * n2)] = dx / (0.5 * dy);
  }
  c.source.resize(static_cast<std::size_t>(n1 * n2));
  auto exact = [](double x, double y) { return std::sin(kPi * y) * (1.0 + 0.5 * std::cos(2.0 * kPi * x)); };
  for (int j = 0; j < n2; ++j)
    for (int i = 0; i < n1; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dy;
      const double f = kPi * kPi * std::sin(kPi * y) + 0.5 * 5.0 * kPi * kPi * std::cos(2.0 * kPi * x) * std::sin(kPi * y);
      c.source[static_cast<std::size_t>(i + n1 * j)] = f * dx * dy;
    }
  ReynoldsFvSolver solver(FvGrid{n1, n2, true});
  Eigen::VectorXd p;
  FvOptions o;
  o.cavitation = Cavitation::none;
  REQUIRE(solver.solve(c, o, p).converged);
  double e = 0.0;
  for (int j = 0; j < n2; ++j)
    for (int i = 0; i < n1; ++i) e = std::max(e, std::abs(p[i + n1 * j] - exact((i + 0.5) * dx, (j + 0.5) * dy)));
  return e;
}

// A pad-like problem on n1 x n2 nodes (direction 1 around the film): variable conductances and a
// converging-diverging source cos(waves * pi * x) + 0.05 j, so that the LCP cavitates part of it.
FvCoefficients pad_problem(int n1, int n2, double waves) {
  FvCoefficients c;
  c.g1.resize(static_cast<std::size_t>((n1 + 1) * n2));
  c.g2.resize(static_cast<std::size_t>(n1 * (n2 + 1)));
  for (std::size_t k = 0; k < c.g1.size(); ++k) c.g1[k] = 1.0 + 0.8 * std::sin(0.9 * static_cast<double>(k));
  for (std::size_t k = 0; k < c.g2.size(); ++k) c.g2[k] = 0.6 + 0.5 * std::cos(0.41 * static_cast<double>(k));
  c.source.resize(static_cast<std::size_t>(n1 * n2));
  for (int j = 0; j < n2; ++j)
    for (int i = 0; i < n1; ++i)
      c.source[static_cast<std::size_t>(i + n1 * j)] = std::cos(waves * kPi * (i + 0.5) / n1) + 0.05 * j;
  return c;
}

// Two solvers that have solved the same problem: the perturbation solve on their factorisations,
// then with a sub-cell diagonal added, agree to round-off.
void check_same_linearisation(ReynoldsFvSolver& a, ReynoldsFvSolver& b, int nodes) {
  Eigen::VectorXd rhs(nodes), d_a, d_b;
  for (int k = 0; k < nodes; ++k) rhs[k] = std::sin(0.3 * k);
  a.solve_linearized(rhs, d_a);
  b.solve_linearized(rhs, d_b);
  CHECK((d_b - d_a).cwiseAbs().maxCoeff() < 1e-12 * d_a.cwiseAbs().maxCoeff());
  std::vector<double> extra(static_cast<std::size_t>(nodes));
  for (std::size_t k = 0; k < extra.size(); ++k) extra[k] = k % 7 == 0 ? 2.5 : 0.0;
  a.refactorize_linearized(extra);
  b.refactorize_linearized(extra);
  a.solve_linearized(rhs, d_a);
  b.solve_linearized(rhs, d_b);
  CHECK((d_b - d_a).cwiseAbs().maxCoeff() < 1e-12 * d_a.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("reynolds_fv: 1-D variable-coefficient problem converges at second order") {
  const double e1 = max_error_sine(40), e2 = max_error_sine(80), e3 = max_error_sine(160);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  CHECK(e3 < 1e-4);
  CHECK(order1 == doctest::Approx(2.0).epsilon(0.1));
  CHECK(order2 == doctest::Approx(2.0).epsilon(0.1));
}

TEST_CASE("reynolds_fv: periodic direction, anisotropic cells, second order") {
  const double e1 = max_error_periodic(24, 16), e2 = max_error_periodic(48, 32);
  CHECK(e2 < 2e-3);
  CHECK(std::log2(e1 / e2) == doctest::Approx(2.0).epsilon(0.1));
}

TEST_CASE("reynolds_fv: Reynolds cavitation solves the LCP, which differs from clipping") {
  const int n = 200;
  const FvCoefficients c = line_problem(n, unit, f_mixed);
  const FvGrid grid{n, 1, false};

  FvOptions full;
  full.cavitation = Cavitation::none;
  Eigen::VectorXd p_full;
  ReynoldsFvSolver s_full(grid);
  s_full.solve(c, full, p_full);
  REQUIRE(p_full.minCoeff() < -0.005);  // the full film is negative in part

  ReynoldsFvSolver solver(grid);
  Eigen::VectorXd p;
  const FvSolveInfo info = solver.solve(c, FvOptions{}, p);
  REQUIRE(info.converged);
  // The active-set front moves by about one node per iteration from the full-film (clipped)
  // front to the Reynolds front; more than that would mean cycling.
  int front_full = 0, front_lcp = 0;
  for (int i = 0; i < n; ++i) {
    if (p_full[i] > 0.0) front_full = i;
    if (p[i] > 0.0) front_lcp = i;
  }
  CHECK(front_lcp > front_full + 5);
  CHECK(info.active_set_iterations <= front_lcp - front_full + 3);
  CHECK(info.cavitated_nodes > 10);
  CHECK(info.complementarity_residual < 1e-12);

  // Complementarity: p >= 0, w = M p - s >= 0, p w = 0, each to round-off.
  Eigen::VectorXd w;
  apply_fv_operator(grid, c, p, w);
  const Eigen::Map<const Eigen::VectorXd> s(c.source.data(), n);
  w -= s;
  const double scale = s.cwiseAbs().maxCoeff();
  CHECK(p.minCoeff() >= 0.0);
  CHECK(w.minCoeff() > -1e-12 * scale);
  CHECK((p.cwiseProduct(w)).cwiseAbs().maxCoeff() < 1e-12 * scale * p.maxCoeff());
  for (int i = 0; i < n; ++i) CHECK((solver.cavitated()[static_cast<std::size_t>(i)] != 0) == (p[i] == 0.0));

  // Independent reference: projected Gauss-Seidel on the same LCP.
  const Eigen::VectorXd ref = projected_gauss_seidel(assemble_fv_matrix(grid, c), s);
  CHECK((p - ref).cwiseAbs().maxCoeff() < 1e-9 * ref.maxCoeff());

  // Clipping the full film (half-Sommerfeld) is a different, non-complementary answer.
  const Eigen::VectorXd clipped = p_full.cwiseMax(0.0);
  CHECK((clipped - p).cwiseAbs().maxCoeff() > 0.05 * p.maxCoeff());
  ReynoldsFvSolver s_half(grid);
  FvOptions half;
  half.cavitation = Cavitation::half_sommerfeld;
  Eigen::VectorXd p_half;
  s_half.solve(c, half, p_half);
  CHECK((p_half - clipped).cwiseAbs().maxCoeff() == 0.0);

  // A warm start from the solution converges in one iteration (the active set is already right).
  Eigen::VectorXd p_warm = p;
  const FvSolveInfo warm = solver.solve(c, FvOptions{}, p_warm);
  CHECK(warm.active_set_iterations == 1);
  CHECK((p_warm - p).cwiseAbs().maxCoeff() < 1e-12 * p.maxCoeff());
}

TEST_CASE("reynolds_fv: 2-D LCP with variable conductances matches projected Gauss-Seidel") {
  const int n1 = 30, n2 = 8;
  const FvGrid grid{n1, n2, true};
  FvCoefficients c;
  c.g1.resize(static_cast<std::size_t>((n1 + 1) * n2));
  c.g2.resize(static_cast<std::size_t>(n1 * (n2 + 1)));
  for (std::size_t k = 0; k < c.g1.size(); ++k) c.g1[k] = 1.0 + 0.7 * std::sin(0.37 * static_cast<double>(k));
  for (std::size_t k = 0; k < c.g2.size(); ++k) c.g2[k] = 2.0 + std::cos(0.23 * static_cast<double>(k));
  c.source.resize(static_cast<std::size_t>(n1 * n2));
  for (int j = 0; j < n2; ++j)
    for (int i = 0; i < n1; ++i) c.source[static_cast<std::size_t>(i + n1 * j)] = std::sin(2.0 * kPi * i / n1) + 0.1;
  ReynoldsFvSolver solver(grid);
  Eigen::VectorXd p;
  const FvSolveInfo info = solver.solve(c, FvOptions{}, p);
  REQUIRE(info.converged);
  CHECK(info.complementarity_residual < 1e-12);
  const Eigen::Map<const Eigen::VectorXd> s(c.source.data(), n1 * n2);
  const Eigen::VectorXd ref = projected_gauss_seidel(assemble_fv_matrix(grid, c), s);
  CHECK((p - ref).cwiseAbs().maxCoeff() < 1e-9 * ref.maxCoeff());
}

TEST_CASE("reynolds_fv: fixed nodes split the domain exactly") {
  // Node 10 of 30 held at p = 0 is the same as two separate lines whose end faces connect to a
  // p = 0 node one full cell away.
  const int n = 30, k = 10;
  FvCoefficients c = line_problem(n, a_lin, f_sin);
  c.fixed.assign(static_cast<std::size_t>(n), 0);
  c.fixed[k] = 1;
  for (Cavitation mode : {Cavitation::none, Cavitation::reynolds}) {
    ReynoldsFvSolver solver(FvGrid{n, 1, false});
    Eigen::VectorXd p;
    FvOptions o;
    o.cavitation = mode;
    REQUIRE(solver.solve(c, o, p).converged);
    CHECK(p[k] == 0.0);

    FvCoefficients left;
    left.g1.assign(c.g1.begin(), c.g1.begin() + k + 1);
    left.g2.assign(static_cast<std::size_t>(2 * k), 0.0);
    left.source.assign(c.source.begin(), c.source.begin() + k);
    FvCoefficients right;
    right.g1.assign(c.g1.begin() + k + 1, c.g1.end());
    right.g2.assign(static_cast<std::size_t>(2 * (n - k - 1)), 0.0);
    right.source.assign(c.source.begin() + k + 1, c.source.end());
    ReynoldsFvSolver sl(FvGrid{k, 1, false}), sr(FvGrid{n - k - 1, 1, false});
    Eigen::VectorXd pl, pr;
    sl.solve(left, o, pl);
    sr.solve(right, o, pr);
    for (int i = 0; i < k; ++i) CHECK(p[i] == doctest::Approx(pl[i]).epsilon(1e-12));
    for (int i = k + 1; i < n; ++i) CHECK(p[i] == doctest::Approx(pr[i - k - 1]).epsilon(1e-12));
  }
}

TEST_CASE("reynolds_fv: UMFPACK agrees with Eigen::SparseLU") {
  const int n1 = 17, n2 = 9;
  const FvGrid grid{n1, n2, true};
  FvCoefficients c;
  c.g1.resize(static_cast<std::size_t>((n1 + 1) * n2));
  c.g2.resize(static_cast<std::size_t>(n1 * (n2 + 1)));
  for (std::size_t k = 0; k < c.g1.size(); ++k) c.g1[k] = 1.0 + 0.9 * std::sin(1.3 * static_cast<double>(k));
  for (std::size_t k = 0; k < c.g2.size(); ++k) c.g2[k] = 0.5 + 0.4 * std::cos(0.7 * static_cast<double>(k));
  c.source.resize(static_cast<std::size_t>(n1 * n2));
  for (std::size_t k = 0; k < c.source.size(); ++k) c.source[k] = std::cos(0.11 * static_cast<double>(k * k));
  c.fixed.assign(c.source.size(), 0);
  c.fixed[40] = c.fixed[41] = c.fixed[100] = 1;

  ReynoldsFvSolver solver(grid);
  Eigen::VectorXd p;
  FvOptions o;
  o.cavitation = Cavitation::none;
  solver.solve(c, o, p);

  const Eigen::SparseMatrix<double> m = assemble_fv_matrix(grid, c);
  Eigen::VectorXd s = Eigen::Map<const Eigen::VectorXd>(c.source.data(), n1 * n2);
  s[40] = s[41] = s[100] = 0.0;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(m);
  REQUIRE(lu.info() == Eigen::Success);
  const Eigen::VectorXd ref = lu.solve(s);
  CHECK((p - ref).cwiseAbs().maxCoeff() < 1e-12 * ref.cwiseAbs().maxCoeff());
  // The matrix really is the operator: M p = s on the film nodes.
  Eigen::VectorXd mp;
  apply_fv_operator(grid, c, p, mp);
  mp[40] = mp[41] = mp[100] = 0.0;  // the operator treats fixed nodes as ordinary ones
  CHECK((mp - s).cwiseAbs().maxCoeff() < 1e-12 * s.cwiseAbs().maxCoeff() * 10);
}

TEST_CASE("reynolds_fv: solve_linearized is the derivative at a fixed active set") {
  const int n = 120;
  const FvGrid grid{n, 1, false};
  const FvCoefficients c = line_problem(n, unit, f_mixed);
  ReynoldsFvSolver solver(grid);
  Eigen::VectorXd p0;
  REQUIRE(solver.solve(c, FvOptions{}, p0).converged);
  Eigen::VectorXd ds(n);
  for (int i = 0; i < n; ++i) ds[i] = 1.0 / n * std::cos(3.0 * i / n);
  Eigen::VectorXd dp;
  solver.solve_linearized(ds, dp);

  // A perturbation small enough to keep the active set: (p(s + d ds) - p(s)) / d = dp exactly.
  const double d = 1e-7;
  FvCoefficients c2 = c;
  for (int i = 0; i < n; ++i) c2.source[static_cast<std::size_t>(i)] += d * ds[i];
  ReynoldsFvSolver solver2(grid);
  Eigen::VectorXd p1;
  solver2.solve(c2, FvOptions{}, p1);
  REQUIRE(solver2.cavitated() == solver.cavitated());
  const Eigen::VectorXd fd = (p1 - p0) / d;
  CHECK((fd - dp).cwiseAbs().maxCoeff() < 1e-6 * dp.cwiseAbs().maxCoeff());
  for (int i = 0; i < n; ++i)
    if (solver.cavitated()[static_cast<std::size_t>(i)]) CHECK(dp[i] == 0.0);
}

TEST_CASE("reynolds_fv: the banded Cholesky gives UMFPACK's solution, active set and linearisation") {
  // A non-periodic pad-like grid (n1 circumferential x n2 axial) with a converging-diverging source,
  // so that the LCP cavitates part of it, variable conductances and two fixed nodes.
  const int n1 = 16, n2 = 11;
  const FvGrid grid{n1, n2, false};
  FvCoefficients c = pad_problem(n1, n2, 1.0);
  c.fixed.assign(c.source.size(), 0);
  c.fixed[37] = c.fixed[90] = 1;
  for (Cavitation mode : {Cavitation::none, Cavitation::reynolds}) {
    FvOptions o;
    o.cavitation = mode;
    ReynoldsFvSolver lu(grid), band(grid, FvFactorization::banded_cholesky);
    Eigen::VectorXd p_lu, p_band;
    const FvSolveInfo i_lu = lu.solve(c, o, p_lu), i_band = band.solve(c, o, p_band);
    REQUIRE(i_lu.converged);
    REQUIRE(i_band.converged);
    CHECK(i_band.factorizations == i_lu.factorizations);
    CHECK(band.cavitated() == lu.cavitated());
    if (mode == Cavitation::reynolds) CHECK(i_lu.cavitated_nodes > 10);  // the free boundary is exercised
    const double scale = p_lu.cwiseAbs().maxCoeff();
    CHECK((p_band - p_lu).cwiseAbs().maxCoeff() < 1e-12 * scale);
    check_same_linearisation(lu, band, n1 * n2);
  }
  // A periodic grid cannot be banded in node order: the request falls back to UMFPACK.
  const FvGrid ring{n1, n2, true};
  ReynoldsFvSolver lu(ring), band(ring, FvFactorization::banded_cholesky);
  Eigen::VectorXd p_lu, p_band;
  lu.solve(c, FvOptions{}, p_lu);
  band.solve(c, FvOptions{}, p_band);
  CHECK((p_band - p_lu).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("reynolds_fv: CHOLMOD gives UMFPACK's solution, active set and linearisation, periodic grid included") {
  // The same pad-like problem as above, on the open and on the periodic grid (the journal's ring,
  // which the banded solver cannot take): two direct solvers of one SPD system agree to round-off.
  const int n1 = 24, n2 = 9;
  const FvCoefficients c = pad_problem(n1, n2, 2.0);
  for (bool periodic : {false, true})
    for (bool with_fixed : {false, true})
      for (Cavitation mode : {Cavitation::none, Cavitation::reynolds}) {
        CAPTURE(periodic);
        CAPTURE(with_fixed);
        FvCoefficients cc = c;
        if (with_fixed) {
          cc.fixed.assign(cc.source.size(), 0);
          cc.fixed[37] = cc.fixed[90] = 1;
        }
        const FvGrid grid{n1, n2, periodic};
        FvOptions o;
        o.cavitation = mode;
        ReynoldsFvSolver lu(grid), chol(grid, FvFactorization::cholmod);
        Eigen::VectorXd p_lu, p_chol;
        const FvSolveInfo i_lu = lu.solve(cc, o, p_lu), i_chol = chol.solve(cc, o, p_chol);
        REQUIRE(i_lu.converged);
        REQUIRE(i_chol.converged);
        CHECK(chol.cavitated() == lu.cavitated());
        if (mode == Cavitation::reynolds) CHECK(i_lu.cavitated_nodes > 20);  // the free boundary is exercised
        const double scale = p_lu.cwiseAbs().maxCoeff();
        CHECK((p_chol - p_lu).cwiseAbs().maxCoeff() < 1e-12 * scale);
        check_same_linearisation(lu, chol, n1 * n2);
        // The residual of CHOLMOD's own solution (independent of UMFPACK): M p = s on the film.
        Eigen::VectorXd mp;
        apply_fv_operator(grid, cc, p_chol, mp);
        for (int k = 0; k < n1 * n2; ++k) {
          const auto ks = static_cast<std::size_t>(k);
          if (chol.cavitated()[ks] || (!cc.fixed.empty() && cc.fixed[ks])) continue;
          CHECK(std::abs(mp[k] - cc.source[ks]) < 1e-12 * (1.0 + std::abs(cc.source[ks])) * 10.0);
        }
      }
}
}}  // namespace BULLGEAR_UNITY_ID
