#include "tyre/tyre_model.h"

namespace offroad::tyre {

std::string_view to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok: return "ok";
    case SolveStatus::not_converged: return "not converged";
    case SolveStatus::no_bracket: return "root not bracketed";
  }
  return "unknown";
}

}  // namespace offroad::tyre
