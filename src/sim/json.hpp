#pragma once
// The one JSON type of the project: insertion-ordered, so result documents list their
// fields in the order they were written (and byte-identical runs stay byte-identical).

#include <nlohmann/json.hpp>

namespace gremlins::sim {
using Json = nlohmann::ordered_json;
}  // namespace gremlins::sim
