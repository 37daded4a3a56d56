#pragma once
// The experiment kinds this build knows, by name.

#include <memory>
#include <string>
#include <vector>

#include "sim/experiment.hpp"

namespace gremlins::sim {

class Registry {
 public:
  void add(std::unique_ptr<ExperimentKind> kind);
  // nullptr if unknown.
  const ExperimentKind* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<ExperimentKind>> kinds_;
};

// Every built-in kind.
const Registry& builtin_registry();

}  // namespace gremlins::sim
