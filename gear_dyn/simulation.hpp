#pragma once
// Public API of the gear-train dynamics runtime (used by `bullgear run`, the sweep engine and the
// what-if tools):
//
//   Case c = load_case("cases/igc_paper.json");
//   Simulation sim(c, "2", {.tables_dir = "results/tables"});
//   sim.set_speed(2280.0);                       // input speed, r/min
//   sim.run_periods(300, nullptr);               // transient
//   int iy4 = sim.dof_index("y4");
//   sim.run_periods(200, [&](const Sample& s) { poincare.push_back(s.q[iy4]); },
//                   Sampling::once_per_mesh_period);
//   State st = sim.state();                      // continuation: start the next speed from here
//
// Everything at this interface is SI (m, rad, N, s; r/min only in names ending _rpm). Internally the
// equations are integrated in the dimensionless form of the paper's eq. (30)-(31) (docs/model.md).
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gear_dyn/case.hpp"
#include "gear_dyn/system.hpp"

namespace bullgear::gear_dyn {

struct SimulationOptions {
  int steps_per_mesh_period = 64;  // default from the convergence study (docs/validation/dynamics.md)
  double newton_tolerance = 1e-10;  // on the dimensionless increment, relative to 1 + |q|
  int max_newton_iterations = 25;
  std::string tables_dir = "results/tables";  // where table-sourced conditions find their tables
  bool instantaneous_bearing_load = false;    // false: static reaction (mean mesh forces + weight)
  bool clamp_table_range = false;  // true: clamp lookups outside a table's range (counted) instead of stopping
  double divergence_limit_m = 5e-3;  // |translation| or |r_b * rotation| beyond this stops the run
  bool gyroscopic = true;            // omega * I_p terms (false only for validation)
  // true: the bearing coefficients (and the factorisation that uses them) are kept while their inputs
  // are bit-identical to the last evaluation's (static bearing loads at an unchanged speed), and the
  // two journals of a gear that share a bearing definition and see the same load are looked up once.
  // The results are bit-identical either way; false re-evaluates every source at every step (tests,
  // benches).
  bool reuse_coefficients = true;
  // "" when valid, else "field: problem" (common/validate.hpp); the Simulation constructor throws it.
  // Ranges: steps_per_mesh_period [4, 100000]; newton_tolerance (0, 0.01]; max_newton_iterations
  // [1, 1000]; divergence_limit_m (0, inf).
  std::string validate() const;
};

// Complete integrator state; copy it to continue a run from another speed (continuation).
struct State {
  double time_s = 0.0;
  double mesh_phase_rad = 0.0;  // Phi = integral of the mesh frequency
  double input_rpm = 0.0;
  long step = 0;
  std::vector<double> q, qdot, qddot;  // SI, in dof_names() order (translations m, rotations rad)
  std::vector<double> journal_q, journal_qdot;  // journal_dofs supports: journal_names() order, m and m/s
  // The integrator's own dimensionless q, q', q'' (what it holds). The SI vectors above are scaled
  // from these and the scaling does not invert exactly in floating point, so set_state restores these
  // (bit-exact continuation: a resumed sweep equals the uninterrupted one) when the SI vectors are
  // still exactly the ones derived from them; an edited or hand-made SI state is scaled instead.
  std::vector<double> q_nd, qdot_nd, qddot_nd;
  // Likewise the integrator's own journal chord DOFs and rates (journal_dofs supports; 4 per gear):
  // journal_q above is mapped from these through a 4x4 chord matrix, which does not invert exactly.
  std::vector<double> journal_q_nd, journal_qdot_nd;
};

struct NewtonStatistics {
  long steps = 0;
  long iterations = 0;          // summed over steps
  int max_iterations_in_step = 0;
  long contact_changes = 0;     // steps in which any mesh changed contact state
  long coefficient_updates = 0; // bearing-coefficient evaluations done (reuse_coefficients skips repeats)
  long table_clamps = 0;        // lookups clamped to a table edge (clamp_table_range only), of those done
  double mean_iterations() const { return steps ? double(iterations) / double(steps) : 0.0; }
};

// One recorded instant. Spans point into the simulation and are valid only during the callback.
struct Sample {
  double time_s = 0.0;
  double input_rpm = 0.0;
  double mesh_phase_rad = 0.0;
  long step = 0;
  std::span<const double> q;                  // all DOFs, dof_names() order
  std::span<const double> qdot;
  std::span<const double> mesh_force_n;       // dynamic mesh force k(t) g(p) + c pdot per mesh, N
  std::span<const double> mesh_deflection_m;  // p = v.q - e(t) along the line of action, per mesh
  std::span<const double> bearing_force_n;    // bearing_names() order: load on each bearing, N
};

enum class Sampling { every_step, once_per_mesh_period };
using Recorder = std::function<void(const Sample&)>;

class Simulation {
 public:
  // Throws InputError for an unknown condition or a table that is missing / does not fit.
  Simulation(const Case& c, const std::string& condition_name, const SimulationOptions& options = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Names: DOFs "x1", "y1", "z1", "thetax1", "thetay1", "thetaz1", ... per gear; meshes "F12", ...;
  // bearings "FB1yL", "FB1zL", "FB1yR", "FB1zR", "FB1x", ... (y, z lateral per journal, x thrust).
  const std::vector<std::string>& dof_names() const;
  const std::vector<std::string>& mesh_names() const;
  const std::vector<std::string>& bearing_names() const;
  // journal_dofs supports: the massless journal DOFs "yJL<gear>", "zJL<gear>", "yJR<gear>", "zJR<gear>"
  // (displacements of the left/right journal centres, m); empty for the other support models.
  const std::vector<std::string>& journal_names() const;
  std::vector<std::string> linear_dof_names() const;  // dof_names() then journal_names(): linear_matrices() order
  int dof_index(const std::string& name) const;   // InputError listing valid names if unknown
  int mesh_index(const std::string& name) const;  // accepts "F24" or "24"
  double half_backlash_m(int mesh) const;         // b of mesh `mesh`
  double mean_mesh_stiffness_n_per_m(int mesh) const;
  double static_mesh_force_n(int mesh) const;     // from the torque balance (x load factor)

  // Constant input speed (r/min). Re-evaluates speed-dependent coefficients; keeps the state.
  void set_speed(double input_rpm);
  // Linear ramp of the input speed from the current speed to `to_rpm` over `duration_s`; after it the
  // speed stays at to_rpm.
  void set_speed_ramp(double to_rpm, double duration_s);
  double input_rpm() const;
  double mesh_frequency_hz() const;  // at the current speed
  double time_step_s() const;        // at the current speed

  // Integrates n mesh periods (at the current speed). recorder may be empty. Throws
  // ComputationError naming the time, gear and quantity on divergence or Newton failure.
  void run_periods(double n_mesh_periods, const Recorder& recorder, Sampling sampling = Sampling::every_step);
  void run_steps(long n_steps, const Recorder& recorder, Sampling sampling = Sampling::every_step);

  State state() const;
  void set_state(const State& s);  // sizes must match; sets the speed to s.input_rpm
  void reset_to_static();          // static equilibrium at the current speed, zero velocity
  const NewtonStatistics& statistics() const;
  void reset_statistics();

  // The assembled model and the current support coefficients (validation, eigen-analysis).
  const SystemModel& system() const;
  const std::vector<GearSupport>& supports() const;  // as of the last coefficient update
  LinearMatrices linear_matrices() const;             // at the current speed, all meshes in contact

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// What a case needs from the table generator: each distinct bearing (by canonical JSON) with the
// shaft-speed range and the static-load range (journal: radial load per bearing; thrust: axial load)
// it sees over the case's input-speed range and all conditions' load factors, with margins.
struct BearingOperatingRange {
  std::string name;      // bearing key in the case (the first one if several share a definition)
  std::vector<std::string> users;  // all case keys with this definition
  Json bearing;          // the bearing object (as in the bearing file)
  bool journal = true;
  double speed_min_rpm = 0.0, speed_max_rpm = 0.0;
  double load_min_n = 0.0, load_max_n = 0.0;
  int n_speed = 15, n_load = 9;
};
// with_margins = false: the ranges the case itself reaches (what a table must cover to be used).
std::vector<BearingOperatingRange> bearing_operating_ranges(const Case& c, bool with_margins = true);

}  // namespace bullgear::gear_dyn
