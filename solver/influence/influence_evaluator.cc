#include "solver/influence/influence_evaluator.h"

#include <stdexcept>

#include "solver/influence/direct_evaluator.h"
#include "solver/influence/tree_evaluator.h"

namespace upanel {

bool InfluenceOptions::IsValid(std::string* error) const {
  if (!(far_field_factor >= 1.0)) {
    if (error) *error = "far_field_factor must be >= 1";
    return false;
  }
  if (!(tree_theta > 0.0 && tree_theta < 1.0)) {
    if (error) *error = "tree_theta must be in (0, 1)";
    return false;
  }
  return true;
}

std::unique_ptr<InfluenceEvaluator> InfluenceEvaluator::Create(const InfluenceOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("influence: " + error);
  switch (options.method) {
    case InfluenceOptions::Method::kDirect:
      return std::make_unique<DirectEvaluator>(options.far_field_factor);
    case InfluenceOptions::Method::kTree:
      return std::make_unique<TreeEvaluator>(options.far_field_factor, options.tree_theta);
  }
  throw std::invalid_argument("influence: unknown method");
}

}  // namespace upanel
