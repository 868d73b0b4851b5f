#pragma once
// json::parse that names the field of a parse error: a number beyond the range
// of a double ("1e400") is a parse error in nlohmann-json, reported at a byte
// offset; this parser tracks the path of keys and indices and reports
// "robots[0].base.p[0]: number overflow ...".

#include <istream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coop::tools {

/// Parses a JSON document; throws std::runtime_error with the field path.
nlohmann::json parseJsonWithPaths(std::istream& in);

}  // namespace coop::tools
