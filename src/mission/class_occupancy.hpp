#pragma once
// How many robots are in one behaviour class at once, and for how long two or more were:
// the redundancy measure of an ALLIANCE run (the mission's docking class, the takeover
// scenario's staged class). The caller decides what counts as entering the class (the
// activation of its first set) and as leaving it (ending a set other than by completing
// it, or completing its last set); this helper only counts.
//
// An overlap is a stretch of time with two or more robots in the class: it opens when
// the second robot enters and closes when the count falls back below two (or at
// finish()). overlap() is the total over all stretches, summed in des::Time;
// max_overlap_s() is the longest single stretch, each stretch's length taken as the
// difference of its ends in seconds (end.to_seconds() - start.to_seconds()).

#include <algorithm>

#include "des/time.hpp"

namespace gremlins::mission {

class ClassOccupancy {
 public:
  // A robot enters the class at t.
  void enter(des::Time t) {
    if (++in_class_ == 2) overlap_since_ = t;
    max_in_class_ = std::max(max_in_class_, in_class_);
  }
  // A robot leaves the class at t.
  void leave(des::Time t) {
    if (in_class_-- == 2) close_overlap(t);
  }
  // The run ends at t: an overlap still open is counted up to t. Call it once.
  void finish(des::Time t) {
    if (in_class_ >= 2) close_overlap(t);
  }

  // Robots in the class now.
  int in_class() const { return in_class_; }
  // The most robots in the class at once.
  int max_in_class() const { return max_in_class_; }
  // Total time with two or more robots in the class.
  des::Time overlap() const { return overlap_; }
  // The longest stretch with two or more robots in the class [s].
  double max_overlap_s() const { return max_overlap_s_; }

 private:
  void close_overlap(des::Time t) {
    overlap_ += t - overlap_since_;
    max_overlap_s_ = std::max(max_overlap_s_, t.to_seconds() - overlap_since_.to_seconds());
  }

  int in_class_ = 0, max_in_class_ = 0;
  des::Time overlap_since_, overlap_;
  double max_overlap_s_ = 0;
};

}  // namespace gremlins::mission
