#include "solver/case_io/json_text.h"

namespace upanel {

std::string JsonText(const Json& value) {
  return value.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace upanel
