#pragma once
// The behaviour sets of a team and how they group into tasks (thesis 5.3.2, 5.3.3).
//
// Sets are numbered 1..n (SetId; 0 is idle). A behaviour class is an ordered list of
// sets that together perform one task with ordering dependencies: its first set is the
// only one entered by impatience; set k+1 becomes applicable only when set k completes
// (its motivation is then raised to theta, so it activates at once). A set outside every
// class is a task of its own. Tasks are numbered 1..: the classes first, in the order
// given, then the sets outside classes in ascending set order; 0 means "no task".
// Every robot of a team runs the same table (the same software), so a board's active
// set names the same task on every robot.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "behavior/board.hpp"
#include "behavior/comms.hpp"

namespace gremlins::behavior {

struct ClassSpec {
  std::string name;
  std::vector<SetId> sets;  // in execution order; 1..kMaxClassSets of them
};

class TaskTable {
 public:
  // Throws std::invalid_argument on an empty class, a class of more than kMaxClassSets
  // sets, a set id outside 1..set_count or a set in two classes.
  TaskTable(int set_count, std::vector<ClassSpec> classes, std::vector<std::string> names = {});

  int set_count() const { return set_count_; }
  int task_count() const { return static_cast<int>(entry_.size()) - 1; }
  int class_count() const { return static_cast<int>(classes_.size()); }
  const ClassSpec& class_spec(int c) const { return classes_.at(static_cast<std::size_t>(c)); }
  const std::string& set_name(SetId s) const { return names_.at(s); }

  TaskId task_of(SetId s) const { return s == kIdle ? TaskId{0} : task_[s]; }
  // The class of a set (0-based), or -1 for a set outside every class.
  int class_of(SetId s) const { return class_[s]; }
  // Position of a set within its class (0-based); 0 for a set outside every class.
  int position(SetId s) const { return position_[s]; }
  // The set through which a task is entered by impatience.
  SetId entry(TaskId t) const { return entry_[t]; }
  // The class of a task, or -1 for a single-set task.
  int class_of_task(TaskId t) const { return task_class_[t]; }
  // The set after s in its class, or kIdle if s is last or outside every class.
  SetId next_in_class(SetId s) const;

 private:
  int set_count_;
  std::vector<ClassSpec> classes_;
  std::vector<std::string> names_;  // index = set id; [0] = "idle"
  std::vector<TaskId> task_;        // index = set id
  std::vector<int> class_, position_;
  std::vector<SetId> entry_;  // index = task id; [0] unused
  std::vector<int> task_class_;
};

}  // namespace gremlins::behavior
