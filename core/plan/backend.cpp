#include "core/plan/backend.hpp"

namespace twinlight::core {

std::string_view backend_name(BackendKind kind) {
  switch (kind) {
    case BackendKind::kModern: return "modern";
    case BackendKind::kLegacy: return "legacy";
    case BackendKind::kNull: break;
  }
  return "null";
}

PlanTarget plan_target(BackendKind kind) {
  switch (kind) {
    case BackendKind::kModern: return PlanTarget::kModern;
    case BackendKind::kLegacy: return PlanTarget::kLegacy;
    case BackendKind::kNull: break;
  }
  return PlanTarget::kBoth;
}

}  // namespace twinlight::core
