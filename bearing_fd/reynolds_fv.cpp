// Finite-volume Reynolds operator, UMFPACK solve of its film block, and the primal-dual active-set
// method for the cavitation LCP (see reynolds_fv.hpp).
#include "bearing_fd/reynolds_fv.hpp"
#include "common/errors.hpp"

#include <Eigen/CholmodSupport>
#include <amd.h>
#include <Eigen/UmfPackSupport>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bullgear::bearing_fd {
namespace {

// The four faces of a node: west/east (direction 1), south/north (direction 2).
struct NodeFaces {
  std::array<double, 4> g{};      // conductance of each face
  std::array<int, 4> neighbour{};  // neighbour node, -1 for a boundary face (to p = 0)
};

void check_sizes(const FvGrid& grid, const FvCoefficients& c) {
  if (grid.n1 < 1 || grid.n2 < 1) throw std::invalid_argument("FvGrid: n1 and n2 must be >= 1");
  const auto n1 = static_cast<std::size_t>(grid.n1);
  const auto n2 = static_cast<std::size_t>(grid.n2);
  if (c.g1.size() != (n1 + 1) * n2 || c.g2.size() != n1 * (n2 + 1) || c.source.size() != n1 * n2 ||
      (!c.fixed.empty() && c.fixed.size() != n1 * n2))
    throw std::invalid_argument("FvCoefficients: array sizes do not match the grid " + std::to_string(grid.n1) +
                                " x " + std::to_string(grid.n2));
}

NodeFaces faces_of(const FvGrid& grid, const FvCoefficients& c, int i, int j) {
  const int n1 = grid.n1;
  const int n2 = grid.n2;
  NodeFaces f;
  // West face = face i, east face = face i+1 (face n1 replaced by face 0 when periodic).
  f.g[0] = c.g1[static_cast<std::size_t>(i + (n1 + 1) * j)];
  f.neighbour[0] = i > 0 ? grid.index(i - 1, j) : (grid.periodic1 ? grid.index(n1 - 1, j) : -1);
  if (grid.periodic1 && i == n1 - 1) {
    f.g[1] = c.g1[static_cast<std::size_t>((n1 + 1) * j)];
    f.neighbour[1] = grid.index(0, j);
  } else {
    f.g[1] = c.g1[static_cast<std::size_t>(i + 1 + (n1 + 1) * j)];
    f.neighbour[1] = i < n1 - 1 ? grid.index(i + 1, j) : -1;
  }
  f.g[2] = c.g2[static_cast<std::size_t>(i + n1 * j)];
  f.neighbour[2] = j > 0 ? grid.index(i, j - 1) : -1;
  f.g[3] = c.g2[static_cast<std::size_t>(i + n1 * (j + 1))];
  f.neighbour[3] = j < n2 - 1 ? grid.index(i, j + 1) : -1;
  return f;
}

// The stencil pattern (all five entries of every row, boundary rows included) as a compressed
// column-major matrix with zero values.
Eigen::SparseMatrix<double> stencil_pattern(const FvGrid& grid) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(grid.nodes()) * 5);
  FvCoefficients dummy;
  dummy.g1.assign(static_cast<std::size_t>((grid.n1 + 1) * grid.n2), 0.0);
  dummy.g2.assign(static_cast<std::size_t>(grid.n1 * (grid.n2 + 1)), 0.0);
  for (int j = 0; j < grid.n2; ++j)
    for (int i = 0; i < grid.n1; ++i) {
      const int p = grid.index(i, j);
      t.emplace_back(p, p, 0.0);
      const NodeFaces f = faces_of(grid, dummy, i, j);
      for (int k = 0; k < 4; ++k)
        if (f.neighbour[static_cast<std::size_t>(k)] >= 0) t.emplace_back(p, f.neighbour[static_cast<std::size_t>(k)], 0.0);
    }
  Eigen::SparseMatrix<double> m(grid.nodes(), grid.nodes());
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

// UMFPACK allocates (and frees) a fresh ~0.5 MB numeric object per factorisation. With glibc's
// default dynamic thresholds every such block is mmapped or trimmed back to the kernel, so each
// factorisation page-faults its whole workspace in again: 3.6 ms instead of 0.7 ms for a periodic
// 72 x 16 land (docs/performance/journal.md). Fixing the thresholds at the values glibc's dynamic
// adjustment tends to anyway (32 MB mmap, 64 MB trim) keeps those blocks in the heap. Process-wide,
// set once; harmless for other allocations (freed memory below 64 MB is retained for reuse).
void tune_allocator_once() {
#if defined(__GLIBC__)
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    return true;
  }();
  (void)done;
#endif
}

}  // namespace

void apply_fv_operator(const FvGrid& grid, const FvCoefficients& coefficients, const Eigen::VectorXd& x,
                       Eigen::VectorXd& y) {
  check_sizes(grid, coefficients);
  if (x.size() != grid.nodes()) throw std::invalid_argument("apply_fv_operator: x has the wrong size");
  y.resize(grid.nodes());
  for (int j = 0; j < grid.n2; ++j)
    for (int i = 0; i < grid.n1; ++i) {
      const int p = grid.index(i, j);
      const NodeFaces f = faces_of(grid, coefficients, i, j);
      double sum = 0.0;
      for (std::size_t k = 0; k < 4; ++k) sum += f.g[k] * (x[p] - (f.neighbour[k] >= 0 ? x[f.neighbour[k]] : 0.0));
      y[p] = sum;
    }
}

struct ReynoldsFvSolver::Impl {
  FvGrid grid;
  Eigen::SparseMatrix<double> matrix;  // fixed pattern; values = last factorised operator
  // Position in matrix.valuePtr() of the entries of row P: diagonal, then the four faces (-1: none).
  std::vector<int> slot_diag;
  std::vector<std::array<int, 4>> slot_face;
  std::vector<std::array<int, 4>> neighbour;  // node across each face, -1: boundary
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  bool analyzed = false;
  bool factorized = false;
  Cavitation last_mode = Cavitation::none;
  std::vector<std::uint8_t> cavitated;
  std::vector<std::uint8_t> frozen;  // fixed or cavitated: p = 0, left out of the factorised block
  Eigen::VectorXd w, pg;
  // What UMFPACK factorises: the film block only (rows and columns of the non-frozen nodes). A
  // frozen node has p = 0, so its column contributes nothing and its row is not needed; a cavitated
  // zone also cuts the periodic ring into a strip whose LU has far less fill. The symbolic analysis
  // is redone when the frozen set changes (about 14 % of a journal point's time, against the
  // factorisation saved: docs/performance/journal.md, step 4).
  std::vector<int> film_nodes;                 // reduced index -> node
  std::vector<int> film_of, r_outer, r_inner;  // workspace of build_reduced_pattern (kept: no reallocation)
  std::vector<int> reduced_src;                // reduced nonzero -> its position in matrix.valuePtr()
  std::vector<std::uint8_t> pattern_frozen;    // frozen set of the reduced pattern and its analysis
  Eigen::SparseMatrix<double> reduced;
  Eigen::VectorXd reduced_rhs, reduced_x;
  // Banded Cholesky (FvFactorization::banded_cholesky on a non-periodic grid): L of the film block
  // in reduced order, row r holding columns r - band .. r at band_l[r * (band + 1) + c - r + band].
  bool banded = false;
  int band = 0;
  std::vector<double> band_l;
  // CHOLMOD (FvFactorization::cholmod): reads the lower triangle of the film block.
  bool use_cholmod = false;
  std::unique_ptr<Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>> chol;
  // CHOLMOD: the film block's unknowns are numbered in the order of one AMD ordering of the whole
  // grid (computed once), and CHOLMOD keeps that order: an AMD run on every change of the active
  // set was 25 % of a journal point's time, the factorisation itself a few per cent.
  std::vector<int> elimination_order;  // node eliminated k-th

  explicit Impl(const FvGrid& g, FvFactorization f)
      : grid(g), banded(f == FvFactorization::banded_cholesky && !g.periodic1), use_cholmod(f == FvFactorization::cholmod) {
    if (grid.n1 < 1 || grid.n2 < 1) throw std::invalid_argument("FvGrid: n1 and n2 must be >= 1");
    tune_allocator_once();
    if (use_cholmod) {
      chol = std::make_unique<Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>>();
      // One AMD ordering (CHOLMOD's default also tries METIS/NESDIS and keeps the best: several
      // times the cost of the factorisation on a film block of a few hundred nodes).
      chol->cholmod().nmethods = 1;
      chol->cholmod().method[0].ordering = CHOLMOD_NATURAL;
      chol->cholmod().postorder = 1;
    }
    // The film operator is an M-matrix (diagonally dominant): LU needs no iterative refinement
    // (UMFPACK's default of 2 steps triples the cost of every back-substitution).
    lu.umfpackControl()(UMFPACK_IRSTEP) = 0;
    matrix = stencil_pattern(grid);
    const auto n = static_cast<std::size_t>(grid.nodes());
    slot_diag.resize(n);
    slot_face.resize(n);
    neighbour.resize(n);
    FvCoefficients dummy;
    dummy.g1.assign(static_cast<std::size_t>((grid.n1 + 1) * grid.n2), 0.0);
    dummy.g2.assign(static_cast<std::size_t>(grid.n1 * (grid.n2 + 1)), 0.0);
    const double* base = matrix.valuePtr();
    for (int j = 0; j < grid.n2; ++j)
      for (int i = 0; i < grid.n1; ++i) {
        const int p = grid.index(i, j);
        slot_diag[static_cast<std::size_t>(p)] = static_cast<int>(&matrix.coeffRef(p, p) - base);
        const NodeFaces f = faces_of(grid, dummy, i, j);
        neighbour[static_cast<std::size_t>(p)] = f.neighbour;
        for (std::size_t k = 0; k < 4; ++k)
          slot_face[static_cast<std::size_t>(p)][k] =
              f.neighbour[k] >= 0 ? static_cast<int>(&matrix.coeffRef(p, f.neighbour[k]) - base) : -1;
      }
    cavitated.assign(n, 0);
    frozen.assign(n, 0);
    if (use_cholmod) elimination_order = grid_elimination_order();
  }

  // The AMD ordering depends on the grid only (n1, n2, periodic1); every journal point builds new
  // solvers, so the orderings of the last few grids are kept per thread (the ordering computed is
  // the same whichever thread computes it: results do not depend on the thread count).
  std::vector<int> grid_elimination_order() const {
    struct Entry {
      int n1, n2;
      bool periodic;
      std::vector<int> order;
    };
    thread_local std::vector<Entry> cache;
    for (const Entry& e : cache)
      if (e.n1 == grid.n1 && e.n2 == grid.n2 && e.periodic == grid.periodic1) return e.order;
    std::vector<int> order(static_cast<std::size_t>(grid.nodes()));
    const int status = amd_order(grid.nodes(), matrix.outerIndexPtr(), matrix.innerIndexPtr(), order.data(), nullptr, nullptr);
    if (status != AMD_OK) throw ComputationError("AMD ordering of the Reynolds grid failed");
    if (cache.size() >= 8) cache.erase(cache.begin());
    cache.push_back(Entry{grid.n1, grid.n2, grid.periodic1, order});
    return order;
  }

  // Writes the operator into the fixed pattern: film rows get the flux balance; frozen rows stay zero
  // (they are not part of the factorised film block).
  void assemble(const FvCoefficients& c) {
    double* v = matrix.valuePtr();
    std::fill(v, v + matrix.nonZeros(), 0.0);
    for (int j = 0; j < grid.n2; ++j)
      for (int i = 0; i < grid.n1; ++i) {
        const int p = grid.index(i, j);
        const auto ps = static_cast<std::size_t>(p);
        if (frozen[ps]) continue;
        const NodeFaces f = faces_of(grid, c, i, j);
        for (std::size_t k = 0; k < 4; ++k) {
          v[slot_diag[ps]] += f.g[k];
          if (slot_face[ps][k] >= 0) v[slot_face[ps][k]] -= f.g[k];
        }
      }
  }

  // The film block's compressed column-major pattern, and where each of its entries sits in `matrix`.
  // Columns and rows keep their order, so the inner indices stay sorted.
  void build_reduced_pattern() {
    const auto n = frozen.size();
    film_of.assign(n, -1);
    film_nodes.clear();
    for (std::size_t e = 0; e < n; ++e) {
      const std::size_t k = use_cholmod ? static_cast<std::size_t>(elimination_order[e]) : e;
      if (!frozen[k]) {
        film_of[k] = static_cast<int>(film_nodes.size());
        film_nodes.push_back(static_cast<int>(k));
      }
    }
    const int nf = static_cast<int>(film_nodes.size());
    const int* outer = matrix.outerIndexPtr();
    const int* inner = matrix.innerIndexPtr();
    r_outer.assign(static_cast<std::size_t>(nf) + 1, 0);
    r_inner.clear();
    reduced_src.clear();
    for (int c = 0; c < nf; ++c) {
      const int col = film_nodes[static_cast<std::size_t>(c)];
      const std::size_t first = r_inner.size();
      for (int e = outer[col]; e < outer[col + 1]; ++e) {
        const int r = film_of[static_cast<std::size_t>(inner[e])];
        if (r < 0) continue;
        r_inner.push_back(r);
        reduced_src.push_back(e);
      }
      // Renumbered (CHOLMOD): sort the column's (at most five) rows, keeping their sources.
      for (std::size_t a = first + 1; a < r_inner.size(); ++a)
        for (std::size_t b = a; b > first && r_inner[b - 1] > r_inner[b]; --b) {
          std::swap(r_inner[b - 1], r_inner[b]);
          std::swap(reduced_src[b - 1], reduced_src[b]);
        }
      r_outer[static_cast<std::size_t>(c) + 1] = static_cast<int>(r_inner.size());
    }
    reduced.resize(nf, nf);
    reduced.resizeNonZeros(static_cast<Eigen::Index>(r_inner.size()));
    std::copy(r_outer.begin(), r_outer.end(), reduced.outerIndexPtr());
    std::copy(r_inner.begin(), r_inner.end(), reduced.innerIndexPtr());
    pattern_frozen = frozen;
    analyzed = false;
  }

  void factorize() {
    if (pattern_frozen != frozen) build_reduced_pattern();
    factorized = false;
    if (film_nodes.empty()) {  // everything cavitated or fixed: p = 0, nothing to factorise
      factorized = true;
      return;
    }
    if (banded) {
      factorize_banded();
      factorized = true;
      return;
    }
    const double* v = matrix.valuePtr();
    double* rv = reduced.valuePtr();
    for (std::size_t e = 0; e < reduced_src.size(); ++e) rv[e] = v[reduced_src[e]];
    if (use_cholmod) {
      if (!analyzed) {
        chol->analyzePattern(reduced);
        if (chol->info() != Eigen::Success) throw ComputationError("CHOLMOD symbolic analysis failed");
        analyzed = true;
      }
      chol->factorize(reduced);
      if (chol->info() != Eigen::Success)
        throw ComputationError("CHOLMOD factorisation failed (singular Reynolds matrix: no boundary face "
                               "or fixed node connected to some part of the film?)");
      factorized = true;
      return;
    }
    if (!analyzed) {
      lu.analyzePattern(reduced);
      if (lu.info() != Eigen::Success) throw ComputationError("UMFPACK symbolic analysis failed");
      analyzed = true;
    }
    lu.factorize(reduced);
    if (lu.info() != Eigen::Success)
      throw ComputationError("UMFPACK numeric factorisation failed (singular Reynolds matrix: no boundary face "
                               "or fixed node connected to some part of the film?)");
    factorized = true;
  }

  // L L^T of the film block, in place in band_l; the block is symmetric positive definite (an
  // M-matrix with a boundary face or frozen neighbour in every connected part).
  void factorize_banded() {
    const int nf = static_cast<int>(film_nodes.size());
    const double* v = matrix.valuePtr();
    band = 0;
    for (int r = 0; r < nf; ++r) {
      const auto node = static_cast<std::size_t>(film_nodes[static_cast<std::size_t>(r)]);
      for (std::size_t k = 0; k < 4; ++k) {
        if (slot_face[node][k] < 0) continue;
        const int c = film_of[static_cast<std::size_t>(neighbour[node][k])];
        if (c >= 0 && c < r) band = std::max(band, r - c);
      }
    }
    const int w = band + 1;
    band_l.assign(static_cast<std::size_t>(nf) * static_cast<std::size_t>(w), 0.0);
    auto at = [&](int r, int c) -> double& { return band_l[static_cast<std::size_t>(r) * w + (c - r + band)]; };
    for (int r = 0; r < nf; ++r) {
      const auto node = static_cast<std::size_t>(film_nodes[static_cast<std::size_t>(r)]);
      at(r, r) = v[slot_diag[node]];
      for (std::size_t k = 0; k < 4; ++k) {
        if (slot_face[node][k] < 0) continue;
        const int c = film_of[static_cast<std::size_t>(neighbour[node][k])];
        if (c >= 0 && c < r) at(r, c) += v[slot_face[node][k]];
      }
    }
    for (int r = 0; r < nf; ++r) {
      const int c0 = std::max(0, r - band);
      double* lr = &band_l[static_cast<std::size_t>(r) * w];
      for (int c = c0; c <= r; ++c) {
        const double* lc = &band_l[static_cast<std::size_t>(c) * w];
        double s = lr[c - r + band];
        // Columns k with both L(r, k) and L(c, k) inside the band: k in [max(c0, c - band), c).
        for (int k = std::max(c0, c - band); k < c; ++k) s -= lr[k - r + band] * lc[k - c + band];
        if (c == r) {
          if (!(s > 0.0))
            throw ComputationError("banded Cholesky of the Reynolds matrix failed (singular film block: no boundary "
                                   "face or fixed node connected to some part of the film?)");
          lr[band] = std::sqrt(s);
        } else {
          lr[c - r + band] = s / lc[band];
        }
      }
    }
  }

  void solve_banded(Eigen::VectorXd& x) const {  // in place: x = (L L^T)^{-1} x
    const int nf = static_cast<int>(film_nodes.size());
    const int w = band + 1;
    for (int r = 0; r < nf; ++r) {
      const double* lr = &band_l[static_cast<std::size_t>(r) * w];
      double s = x[r];
      for (int k = std::max(0, r - band); k < r; ++k) s -= lr[k - r + band] * x[k];
      x[r] = s / lr[band];
    }
    for (int r = nf - 1; r >= 0; --r) {
      x[r] /= band_l[static_cast<std::size_t>(r) * w + band];
      const double xr = x[r];
      const double* lr = &band_l[static_cast<std::size_t>(r) * w];
      for (int k = std::max(0, r - band); k < r; ++k) x[k] -= lr[k - r + band] * xr;
    }
  }

  // Solves with the current factorisation: x = 0 on frozen nodes, the film block solved for the rest
  // (the rhs of frozen rows is ignored).
  void solve_frozen(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    x.setZero(static_cast<Eigen::Index>(frozen.size()));
    const auto nf = static_cast<Eigen::Index>(film_nodes.size());
    if (nf == 0) return;
    reduced_rhs.resize(nf);
    for (Eigen::Index r = 0; r < nf; ++r) reduced_rhs[r] = b[film_nodes[static_cast<std::size_t>(r)]];
    if (banded) {
      reduced_x = reduced_rhs;
      solve_banded(reduced_x);
    } else if (use_cholmod) {
      reduced_x = chol->solve(reduced_rhs);
    } else {
      reduced_x = lu.solve(reduced_rhs);
    }
    for (Eigen::Index r = 0; r < nf; ++r) x[film_nodes[static_cast<std::size_t>(r)]] = reduced_x[r];
  }
};

ReynoldsFvSolver::ReynoldsFvSolver(const FvGrid& grid, FvFactorization factorization)
    : impl_(std::make_unique<Impl>(grid, factorization)) {}
ReynoldsFvSolver::~ReynoldsFvSolver() = default;
ReynoldsFvSolver::ReynoldsFvSolver(ReynoldsFvSolver&&) noexcept = default;
ReynoldsFvSolver& ReynoldsFvSolver::operator=(ReynoldsFvSolver&&) noexcept = default;

const std::vector<std::uint8_t>& ReynoldsFvSolver::cavitated() const { return impl_->cavitated; }
const FvGrid& ReynoldsFvSolver::grid() const { return impl_->grid; }

FvSolveInfo ReynoldsFvSolver::solve(const FvCoefficients& c, const FvOptions& options, Eigen::VectorXd& p) {
  Impl& m = *impl_;
  check_sizes(m.grid, c);
  const int n = m.grid.nodes();
  const auto nu = static_cast<std::size_t>(n);
  const Eigen::Map<const Eigen::VectorXd> s(c.source.data(), n);
  const double s_scale = std::max(s.cwiseAbs().maxCoeff(), 1e-300);
  auto is_fixed = [&](std::size_t k) { return !c.fixed.empty() && c.fixed[k] != 0; };

  FvSolveInfo info;
  m.last_mode = options.cavitation;
  std::fill(m.cavitated.begin(), m.cavitated.end(), 0);

  if (options.cavitation != Cavitation::reynolds) {
    for (std::size_t k = 0; k < nu; ++k) m.frozen[k] = is_fixed(k) ? 1 : 0;
    m.assemble(c);
    m.factorize();
    m.solve_frozen(s, p);
    info.factorizations = 1;
    info.active_set_iterations = 1;
    if (options.cavitation == Cavitation::half_sommerfeld) {
      for (std::size_t k = 0; k < nu; ++k)
        if (p[static_cast<Eigen::Index>(k)] < 0.0) {
          p[static_cast<Eigen::Index>(k)] = 0.0;
          m.cavitated[k] = 1;
          ++info.cavitated_nodes;
        }
    }
    info.converged = true;
    return info;
  }

  // Primal-dual active set (Hintermueller, Ito & Kunisch 2002) for p >= 0, w = M p - s >= 0,
  // p.w = 0. Active (cavitated) set A: p = 0; on the rest w = 0. Update: A = {p - w/M_ii < 0},
  // which for an M-matrix converges monotonically in a finite (in practice small) number of steps.
  const bool have_guess = p.size() == n && (p.array() > 0.0).any();
  std::vector<std::uint8_t>& active = m.cavitated;
  for (std::size_t k = 0; k < nu; ++k) {
    const auto ke = static_cast<Eigen::Index>(k);
    active[k] = is_fixed(k) ? 0 : static_cast<std::uint8_t>(have_guess ? !(p[ke] > 0.0) : 0);
  }
  if (p.size() != n) p = Eigen::VectorXd::Zero(n);

  for (int it = 1; it <= options.max_active_set_iterations; ++it) {
    for (std::size_t k = 0; k < nu; ++k) m.frozen[k] = static_cast<std::uint8_t>(is_fixed(k) || active[k]);
    m.assemble(c);
    m.factorize();
    m.solve_frozen(s, p);
    info.factorizations = it;
    info.active_set_iterations = it;
    apply_fv_operator(m.grid, c, p, m.w);
    m.w -= s;
    const double p_tol = 1e-13 * std::max(p.cwiseAbs().maxCoeff(), 1e-300);
    const double w_tol = 1e-13 * s_scale;
    int changes = 0;
    for (std::size_t k = 0; k < nu; ++k) {
      if (is_fixed(k)) continue;
      const auto ke = static_cast<Eigen::Index>(k);
      const bool now = active[k] ? !(m.w[ke] < -w_tol) : (p[ke] < -p_tol);
      if (now != static_cast<bool>(active[k])) {
        active[k] = static_cast<std::uint8_t>(now);
        ++changes;
      }
    }
    if (changes == 0) {
      info.converged = true;
      break;
    }
    // The update above grows the film by about one node per iteration (a cavitated node re-enters
    // only once its film neighbour's pressure pulls w below zero). One symmetric projected
    // Gauss-Seidel sweep from the current p carries that information several nodes along the sweep
    // direction for the cost of a few matrix-vector products; nodes it makes positive re-enter the
    // film now. Only the next guess changes: convergence is still declared by the update above on
    // an exactly solved active set, so the solution is the same.
    {
      m.pg = p.cwiseMax(0.0);
      for (int pass = 0; pass < 2; ++pass)
          for (int jj = 0; jj < m.grid.n2; ++jj)
            for (int ii = 0; ii < m.grid.n1; ++ii) {
              const int i = pass == 0 ? ii : m.grid.n1 - 1 - ii, j = pass == 0 ? jj : m.grid.n2 - 1 - jj;
              const int P = m.grid.index(i, j);
              if (is_fixed(static_cast<std::size_t>(P))) { m.pg[P] = 0.0; continue; }
              const NodeFaces f = faces_of(m.grid, c, i, j);
              double num = s[P], den = 0.0;
              for (std::size_t kk = 0; kk < 4; ++kk) {
                den += f.g[kk];
                if (f.neighbour[kk] >= 0) num += f.g[kk] * m.pg[f.neighbour[kk]];
              }
              m.pg[P] = std::max(0.0, num / den);
            }
      for (std::size_t k = 0; k < nu; ++k)
        if (active[k] && m.pg[static_cast<Eigen::Index>(k)] > 0.0 && !is_fixed(k)) active[k] = 0;
    }
  }
  // The factorisation belongs to the last active set. Round-off negatives on degenerate nodes
  // (p ~ 0 and w ~ 0) are clipped; the residual below measures what remains.
  double worst = 0.0;
  for (std::size_t k = 0; k < nu; ++k) {
    const auto ke = static_cast<Eigen::Index>(k);
    if (is_fixed(k)) continue;
    if (p[ke] < 0.0) p[ke] = 0.0;
  }
  apply_fv_operator(m.grid, c, p, m.w);
  m.w -= s;
  for (std::size_t k = 0; k < nu; ++k) {
    const auto ke = static_cast<Eigen::Index>(k);
    if (is_fixed(k)) continue;
    worst = std::max(worst, std::abs(std::min(p[ke], m.w[ke])));
    if (active[k]) ++info.cavitated_nodes;
  }
  info.complementarity_residual = worst / s_scale;
  // Frozen rows are exactly the cavitated + fixed nodes of the factorisation kept for
  // solve_linearized (unless the iteration limit was hit, when `active` is one update ahead).
  if (!info.converged)
    for (std::size_t k = 0; k < nu; ++k) active[k] = static_cast<std::uint8_t>(m.frozen[k] && !is_fixed(k));
  return info;
}

void ReynoldsFvSolver::solve_linearized(const Eigen::VectorXd& rhs, Eigen::VectorXd& dp) const {
  Impl& m = *impl_;
  if (!m.factorized) throw std::logic_error("ReynoldsFvSolver::solve_linearized called before solve");
  if (rhs.size() != m.grid.nodes()) throw std::invalid_argument("solve_linearized: rhs has the wrong size");
  m.solve_frozen(rhs, dp);
  // Guembel: the factorisation is the full-film one; the clipped field's perturbation vanishes
  // where the full-film pressure was negative.
  if (m.last_mode == Cavitation::half_sommerfeld)
    for (std::size_t k = 0; k < m.cavitated.size(); ++k)
      if (m.cavitated[k]) dp[static_cast<Eigen::Index>(k)] = 0.0;
}

void ReynoldsFvSolver::refactorize_linearized(const std::vector<double>& extra_diagonal) {
  Impl& m = *impl_;
  if (!m.factorized) throw std::logic_error("ReynoldsFvSolver::refactorize_linearized called before solve");
  if (extra_diagonal.size() != m.frozen.size())
    throw std::invalid_argument("refactorize_linearized: extra_diagonal has the wrong size");
  double* v = m.matrix.valuePtr();
  bool any = false;
  for (std::size_t k = 0; k < m.frozen.size(); ++k)
    if (!m.frozen[k] && extra_diagonal[k] != 0.0) {
      v[m.slot_diag[k]] += extra_diagonal[k];
      any = true;
    }
  if (any) m.factorize();
}

Eigen::SparseMatrix<double> assemble_fv_matrix(const FvGrid& grid, const FvCoefficients& coefficients) {
  check_sizes(grid, coefficients);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(grid.nodes()) * 5);
  for (int j = 0; j < grid.n2; ++j)
    for (int i = 0; i < grid.n1; ++i) {
      const int p = grid.index(i, j);
      if (!coefficients.fixed.empty() && coefficients.fixed[static_cast<std::size_t>(p)]) {
        t.emplace_back(p, p, 1.0);
        continue;
      }
      const NodeFaces f = faces_of(grid, coefficients, i, j);
      for (std::size_t k = 0; k < 4; ++k) {
        t.emplace_back(p, p, f.g[k]);
        if (f.neighbour[k] >= 0) t.emplace_back(p, f.neighbour[k], -f.g[k]);
      }
    }
  Eigen::SparseMatrix<double> m(grid.nodes(), grid.nodes());
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace bullgear::bearing_fd
