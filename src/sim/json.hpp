#pragma once
// The one JSON type of the project: insertion-ordered, so result documents list their
// fields in the order they were written (and byte-identical runs stay byte-identical).

#include <optional>

#include <nlohmann/json.hpp>

namespace gremlins::sim {
using Json = nlohmann::ordered_json;

// A typed result's optional field: its value, or null.
template <class T>
Json or_null(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}
}  // namespace gremlins::sim
