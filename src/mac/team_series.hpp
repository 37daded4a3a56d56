#pragma once
// Time series of a MAC team, for the MAC experiments' "series" (docs/trace.md, "Series in
// results"): what the team looked like over the run, as change points, thinned so that a
// 1000-robot run stays small.
//
// TeamSeries watches the ground truth (it is a MacObserver; put it in a TeamRecorder's
// `forward` list so that it sees each frame after the recorder recorded its period):
//   members            robots in the team of the lowest-id leader (Team::leader()), 0 when
//                      no robot leads: a step series
//   joined             members of every leader's team together (more than `members` only
//                      while two leaders lead at once)
//   members_leader_<id> per leader that had members, only when two or more did (with one,
//                      it is `members`)
//   leader             the lowest-id leader, null when none (an id: categorical); every
//                      change of leader is kept whatever the cap
//   leaders            robots in the leader role (two or more: a leadership conflict)
//   leaders_elected    claims of the leader role so far (became_leader), cumulative
//   removals           members dropped for missed polls so far (member_removed), cumulative
//   frame_period_s     each frame's measured period (TeamRecorder: the interval since the
//                      previous frame of the same leadership), at the frame's start
// A step series holds its value from one point to the next; finish() adds its value at
// the run's end. Several changes at one instant make one point (the last value).
// Member counts are re-read from each frame start (its member count), and moved by
// member_added / member_removed / member_left in between; a leader that stops leading
// has no team.
//
// Thinning: a series of more than max_points points keeps its first and last point, every
// pinned point (the leader series pins every point: each is a change of leader), and
// max_points minus those from the rest, evenly by rank (deterministic). A thinned step
// series shows a subset of the change points: between two kept points it shows the
// earlier one's value, so a change can appear later than it happened. With more pinned
// points than max_points (a leader changing more than max_points times) all pinned points
// are kept. Times are the simulated instants of the events (ns).

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "des/time.hpp"
#include "mac/observer.hpp"

namespace gremlins::mac {

class TeamRecorder;

// The default cap on a series' points: enough for the shape of a run, small at 1000
// robots (a series of 256 points is about 8 KB of JSON).
inline constexpr std::size_t kSeriesMaxPoints = 256;

// Indices of the points to keep of n (in order): see "Thinning" above. `pinned` has n
// entries, or none.
std::vector<std::size_t> thin_indices(std::size_t n, const std::vector<bool>& pinned,
                                      std::size_t max_points);

struct Series {
  std::string name, unit;
  bool integral = true;  // values are whole numbers (counts, ids)
  std::vector<des::Time> t;
  std::vector<std::optional<double>> v;  // nullopt: no value (no leader)
  std::vector<bool> pinned;

  // A change point at t >= the last point's time: a point at the same instant is
  // replaced; a value equal to the current one adds nothing (step series).
  void step(des::Time at, std::optional<double> value, bool pin = false);
  // A sample (every call adds a point).
  void sample(des::Time at, double value);
  // The series thinned to max_points (see above).
  Series thinned(std::size_t max_points) const;
};

class TeamSeries : public MacObserver {
 public:
  // `rec`: the recorder whose frame periods the frame_period_s series samples.
  explicit TeamSeries(const TeamRecorder& rec, std::size_t max_points = kSeriesMaxPoints);

  void became_leader(RobotId r, des::Time t) override;
  void stopped_leading(RobotId r, des::Time t) override;
  void frame_started(RobotId l, des::Time t, std::size_t m) override;
  void member_added(RobotId l, RobotId r, des::Time t) override;
  void member_removed(RobotId l, RobotId r, des::Time t) override;
  void member_left(RobotId l, RobotId r, des::Time t) override;

  // The series at the run's end `end` (>= every event's time), thinned, in the order of
  // the header's list (members_leader_<id> by id, after removals).
  std::vector<Series> finish(des::Time end) const;

 private:
  void lead(RobotId r, des::Time t);
  void count(RobotId l, std::int64_t m, des::Time t);
  void update(des::Time t);

  const TeamRecorder& rec_;
  std::size_t max_points_;
  std::size_t periods_seen_ = 0;
  std::set<RobotId> leaders_;
  std::map<RobotId, std::int64_t> members_;  // of each current leader
  std::uint64_t elected_ = 0, removed_ = 0;
  Series s_members_, s_joined_, s_leader_, s_leaders_, s_elected_, s_removals_, s_period_;
  std::map<RobotId, Series> by_leader_;
};

}  // namespace gremlins::mac
