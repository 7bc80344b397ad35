// JsonText: the one JSON writer of the project. summary.json (run_driver.cc) and every
// fit_KIND.json (fit/fit_command_runner.cc) are built as a Json value and serialised here, so they
// share one set of rules: nlohmann-json's serialiser, two-space indent, keys in the order they were
// added (ordered_json), doubles in the shortest form that reads back to the same value (full
// precision, unlike the tables' ten digits), non-finite numbers as null, and text that is not
// valid UTF-8 (a file name can be anything) replaced by U+FFFD rather than failing the run.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace upanel {

using Json = nlohmann::ordered_json;

// The document, ending with a newline.
std::string JsonText(const Json& value);

}  // namespace upanel
