#include "behavior/task_table.hpp"

namespace gremlins::behavior {

TaskTable::TaskTable(int set_count, std::vector<ClassSpec> classes, std::vector<std::string> names)
    : set_count_(set_count), classes_(std::move(classes)) {
  if (set_count < 1 || set_count > kMaxSets)
    throw std::invalid_argument("set count must be in 1.." + std::to_string(kMaxSets));
  const auto n = static_cast<std::size_t>(set_count) + 1;
  names_.assign(n, "");
  names_[0] = "idle";
  for (std::size_t s = 1; s < n; ++s)
    names_[s] = s - 1 < names.size() ? names[s - 1] : "set " + std::to_string(s);
  task_.assign(n, 0);
  class_.assign(n, -1);
  position_.assign(n, 0);
  entry_.assign(1, kIdle);
  task_class_.assign(1, -1);
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    const auto& cs = classes_[c];
    if (cs.sets.empty()) throw std::invalid_argument("class '" + cs.name + "' has no sets");
    if (cs.sets.size() > static_cast<std::size_t>(kMaxClassSets))
      throw std::invalid_argument("class '" + cs.name + "' has more than " +
                                  std::to_string(kMaxClassSets) + " sets");
    const auto task = static_cast<TaskId>(entry_.size());
    for (std::size_t k = 0; k < cs.sets.size(); ++k) {
      const SetId s = cs.sets[k];
      if (s < 1 || s > set_count)
        throw std::invalid_argument("class '" + cs.name + "': bad set id");
      if (class_[s] >= 0)
        throw std::invalid_argument("set " + std::to_string(s) + " is in two classes");
      class_[s] = static_cast<int>(c);
      position_[s] = static_cast<int>(k);
      task_[s] = task;
    }
    entry_.push_back(cs.sets.front());
    task_class_.push_back(static_cast<int>(c));
  }
  for (int s = 1; s <= set_count; ++s) {
    if (class_[static_cast<std::size_t>(s)] >= 0) continue;
    task_[static_cast<std::size_t>(s)] = static_cast<TaskId>(entry_.size());
    entry_.push_back(static_cast<SetId>(s));
    task_class_.push_back(-1);
  }
  if (entry_.size() > 256) throw std::invalid_argument("more than 255 tasks");
}

SetId TaskTable::next_in_class(SetId s) const {
  const int c = class_of(s);
  if (c < 0) return kIdle;
  const auto& sets = classes_[static_cast<std::size_t>(c)].sets;
  const auto k = static_cast<std::size_t>(position_[s]) + 1;
  return k < sets.size() ? sets[k] : kIdle;
}

}  // namespace gremlins::behavior
