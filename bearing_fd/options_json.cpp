#include "bearing_fd/options_json.hpp"

namespace bullgear::bearing_fd {

const char* cavitation_text(Cavitation c) {
  switch (c) {
    case Cavitation::none: return "none";
    case Cavitation::half_sommerfeld: return "half_sommerfeld";
    case Cavitation::reynolds: return "reynolds";
  }
  return "reynolds";
}

const char* factorization_text(FvFactorization f) {
  switch (f) {
    case FvFactorization::umfpack: return "umfpack";
    case FvFactorization::banded_cholesky: return "banded_cholesky";
    case FvFactorization::cholmod: return "cholmod";
  }
  return "umfpack";
}

Json to_json(const JournalOptions& o) {
  Json j{{"n_circumferential", o.n_circumferential},
              {"n_axial", o.n_axial},
              {"force_tolerance", o.force_tolerance},
              {"max_equilibrium_iterations", o.max_equilibrium_iterations},
              {"max_active_set_iterations", o.max_active_set_iterations},
              {"linearized_coefficients", o.linearized_coefficients},
              {"place_free_boundary", o.place_free_boundary},
              {"perturbation", o.perturbation},
              {"max_eccentricity", o.max_eccentricity},
              {"whirl_ratio", o.whirl_ratio}};
  // Only when not the default: the identity (input hash) of every table made with UMFPACK, before
  // the option existed or after, stays the same.
  if (o.factorization != FvFactorization::umfpack) j["factorization"] = factorization_text(o.factorization);
  return j;
}

Json to_json(const ThrustOptions& o) {
  return Json{{"n_radial", o.n_radial},
              {"n_circumferential", o.n_circumferential},
              {"load_tolerance", o.load_tolerance},
              {"max_equilibrium_iterations", o.max_equilibrium_iterations},
              {"max_active_set_iterations", o.max_active_set_iterations},
              {"whirl_ratio", o.whirl_ratio},
              {"cavitation", cavitation_text(o.cavitation)},
              {"grid_stretching", o.grid_stretching}};
}

}  // namespace bullgear::bearing_fd
