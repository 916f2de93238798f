#pragma once
// The discrete Reynolds problem shared by the journal and the thrust solvers: a finite-volume
// five-point stencil on a structured n1 x n2 grid of pressure nodes, solved with UMFPACK, with
// cavitation as a linear complementarity problem (Swift-Stieber / Reynolds condition).
//
// Node (i, j), i in [0, n1), j in [0, n2), has index i + n1*j. Direction 1 is the sliding
// (circumferential) direction and may be periodic; direction 2 is axial (journal) or radial (thrust).
// The flux balance at node P reads
//     sum over its four faces f of  G_f * (p_P - p_neighbour(f))  =  s_P          (M p = s)
// where a face on the domain boundary connects to p = 0 (the caller folds the half-cell distance
// into G_f). M is a symmetric M-matrix, positive definite as soon as one boundary face or fixed
// node exists. With cavitation the problem is the LCP
//     p >= 0,   w = M p - s >= 0,   p_i * w_i = 0,
// solved by a primal-dual active-set method; only the numeric factorisation is redone per
// iteration (the symbolic analysis of the stencil pattern is done once per solver object).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>
#include <vector>

namespace bullgear::bearing_fd {

struct FvGrid {
  int n1 = 0;
  int n2 = 0;
  bool periodic1 = false;
  int nodes() const { return n1 * n2; }
  int index(int i, int j) const { return i + n1 * j; }
};

struct FvCoefficients {
  // Conductances of faces normal to direction 1: g1[f + (n1 + 1) * j], f in [0, n1]. Face f lies
  // between nodes f-1 and f; faces 0 and n1 are boundary faces (to p = 0). With periodic1, face 0
  // joins node n1-1 to node 0 and face n1 is ignored.
  std::vector<double> g1;
  // Conductances of faces normal to direction 2: g2[i + n1 * f], f in [0, n2]; face f lies between
  // nodes (i, f-1) and (i, f); faces 0 and n2 are boundary faces (to p = 0).
  std::vector<double> g2;
  // Source s_P at each node (n1*n2): the discretised wedge + squeeze terms, sign as in M p = s.
  std::vector<double> source;
  // Optional (empty, or n1*n2 entries): 1 marks a node held at p = 0 (supply groove, seal).
  std::vector<std::uint8_t> fixed;
};

enum class Cavitation {
  none,             // full film, p may be negative (full Sommerfeld)
  half_sommerfeld,  // Guembel: full-film solution, negative pressures then discarded
  reynolds          // Swift-Stieber: LCP above (p >= 0, zero flux defect where cavitated)
};

struct FvOptions {
  Cavitation cavitation = Cavitation::reynolds;
  int max_active_set_iterations = 200;
};

// How the film block is factorised. Both are exact (direct) solvers of the same symmetric
// M-matrix; results agree to round-off. UMFPACK (sparse LU with a fill-reducing ordering) suits
// periodic rings and large grids. The banded Cholesky factorises the block in its natural node
// order (i fastest), bandwidth <= n1: for the small non-periodic grids of tilting pads (16 x 16
// nodes) it costs a few tens of microseconds where UMFPACK's fixed overhead (symbolic analysis
// on every change of the cavitated set, allocation) costs several hundred
// (docs/performance/tilting_pad_journal.md). A periodic grid always uses UMFPACK.
// CHOLMOD (SuiteSparse's sparse Cholesky, simplicial LDL^T with AMD) exploits the symmetry that
// UMFPACK's LU ignores: an option for any grid, periodic included (docs/performance/journal.md).
enum class FvFactorization { umfpack, banded_cholesky, cholmod };

struct FvSolveInfo {
  bool converged = false;
  int active_set_iterations = 0;
  int factorizations = 0;
  int cavitated_nodes = 0;
  double complementarity_residual = 0.0;  // max |min(p, w)| / max|s|, 0 for an exact solution
};

class ReynoldsFvSolver {
 public:
  explicit ReynoldsFvSolver(const FvGrid& grid, FvFactorization factorization = FvFactorization::umfpack);
  ~ReynoldsFvSolver();
  ReynoldsFvSolver(ReynoldsFvSolver&&) noexcept;
  ReynoldsFvSolver& operator=(ReynoldsFvSolver&&) noexcept;

  // Solves for p. On entry p may hold a guess (its p > 0 set seeds the active set; an empty or
  // wrongly sized p is replaced by zeros). On exit p is the solution (>= 0 unless Cavitation::none).
  FvSolveInfo solve(const FvCoefficients& coefficients, const FvOptions& options, Eigen::VectorXd& p);

  // After solve(): solves M dp = rhs on the film (non-cavitated, non-fixed) nodes of that solution,
  // with dp = 0 on cavitated and fixed nodes, reusing the last numeric factorisation. This is the
  // perturbation equation of the dynamic coefficients (film boundary held: exact to first order
  // for the Reynolds condition, where p and its gradient vanish at rupture).
  void solve_linearized(const Eigen::VectorXd& rhs, Eigen::VectorXd& dp) const;

  // After solve(): refactorises the film operator of that solution with `extra_diagonal` (one
  // entry per node, >= 0, ignored on cavitated/fixed nodes) added to the diagonal; later
  // solve_linearized calls use it. Used to place the Dirichlet condition dp = 0 of a perturbation
  // problem at the sub-cell position of the rupture boundary (a stronger link to p = 0).
  void refactorize_linearized(const std::vector<double>& extra_diagonal);

  // 1 for nodes cavitated (p = 0 by complementarity) in the last solve.
  const std::vector<std::uint8_t>& cavitated() const;
  const FvGrid& grid() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// y = M x for the operator defined by `coefficients` (all nodes, fixed nodes treated as ordinary):
// used to build perturbation right-hand sides such as -dM * p0.
void apply_fv_operator(const FvGrid& grid, const FvCoefficients& coefficients, const Eigen::VectorXd& x,
                       Eigen::VectorXd& y);

// The full-film matrix M (column-major), fixed nodes as identity rows: for cross-checks with other
// sparse solvers (tests) and for callers that want the operator explicitly.
Eigen::SparseMatrix<double> assemble_fv_matrix(const FvGrid& grid, const FvCoefficients& coefficients);

}  // namespace bullgear::bearing_fd
