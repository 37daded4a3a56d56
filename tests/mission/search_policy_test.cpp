// search_policy: under "sequential" a robot's search is inhibited while it hears a peer
// in the docking class, so a search overlaps a peer's docking only for as long as the
// peer's board takes to arrive; under "concurrent" searches run beside docks. A property
// over seeds, on the typed mission (no JSON).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "mission/mission.hpp"
#include "mission/observer.hpp"
#include "mission/table.hpp"

namespace gremlins::mission {
namespace {

struct Interval {
  int robot;
  double from, to;
};

// Records every search (find-leader set) and every stay in the docking class.
class Intervals final : public MissionObserver {
 public:
  void activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                 behavior::ActivationCause) override {
    if (s == kMethodical || s == kWander) search_from[r] = t.to_seconds();
    if (s == kDetermine) class_from[r] = t.to_seconds();
  }
  void deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                   behavior::EndCause c) override {
    if ((s == kMethodical || s == kWander) && search_from.count(r)) {
      searches.push_back({r, search_from[r], t.to_seconds()});
      search_from.erase(r);
    }
    const bool left = in_docking_class(s) && (c != behavior::EndCause::completed || s == kPerform);
    if (left && class_from.count(r)) {
      docking.push_back({r, class_from[r], t.to_seconds()});
      class_from.erase(r);
    }
  }
  void ended(double t, const std::string&) override {
    for (const auto& [r, f] : search_from) searches.push_back({r, f, t});
    for (const auto& [r, f] : class_from) docking.push_back({r, f, t});
  }
  // The longest time any robot searched while another was in the docking class [s].
  double longest_overlap_s() const {
    double worst = 0;
    for (const auto& a : searches)
      for (const auto& b : docking)
        if (a.robot != b.robot)
          worst = std::max(worst, std::min(a.to, b.to) - std::max(a.from, b.from));
    return worst;
  }
  std::map<int, double> search_from, class_from;
  std::vector<Interval> searches, docking;
};

MissionConfig six_robots(SearchPolicy policy) {
  MissionConfig c;
  c.robots = 6;
  c.climb = false;
  c.duration_s = 1200;
  c.search_policy = policy;
  c.alliance.delta_slow = behavior::PerSetValue::scalar(1.28);
  c.alliance.phi_s = behavior::PerSetValue::scalar(120);
  c.alliance.lambda_s = {{{100000, 120, 120, 120, 120, 120, 120, 120}}};
  return c;
}

TEST(SearchPolicy, SequentialSearchNeverOutlastsThePeersBoardConcurrentSearchDoes) {
  double concurrent_worst = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Intervals seq;
    const MissionConfig cs = six_robots(SearchPolicy::sequential);
    const MissionResult rs = run_mission(cs, seed, 0, &seq);
    ASSERT_TRUE(rs.medium.frame_period_s) << "seed " << seed;
    ASSERT_FALSE(rs.docks.empty()) << "seed " << seed;
    // The board goes out in the peer's next slot (at most a frame; one lost board adds
    // another), and the searcher looks at its next update.
    const double bound = 2 * *rs.medium.frame_period_s + 2 * cs.alliance.update_period_s;
    EXPECT_FALSE(seq.searches.empty()) << "seed " << seed;
    EXPECT_LE(seq.longest_overlap_s(), bound) << "seed " << seed;

    Intervals con;
    (void)run_mission(six_robots(SearchPolicy::concurrent), seed, 0, &con);
    concurrent_worst = std::max(concurrent_worst, con.longest_overlap_s());
    EXPECT_GT(con.longest_overlap_s(), con.searches.empty() ? -1.0 : 0.0) << "seed " << seed;
  }
  // The property can fail: without the inhibition searches run through whole docks.
  EXPECT_GT(concurrent_worst, 10.0);
}

TEST(SearchPolicy, EachRobotMayUseItsOwnSearch) {
  MissionConfig c = six_robots(SearchPolicy::concurrent);
  c.search = {SearchMode::methodical, SearchMode::wander, SearchMode::methodical,
              SearchMode::wander,     SearchMode::wander, SearchMode::methodical};
  struct Sets final : MissionObserver {
    void activated(behavior::RobotId r, behavior::SetId s, des::Time,
                   behavior::ActivationCause) override {
      if (s == kMethodical || s == kWander) used[r].push_back(s);
    }
    std::map<int, std::vector<behavior::SetId>> used;
  } obs;
  (void)run_mission(c, 1, 0, &obs);
  ASSERT_FALSE(obs.used.empty());
  for (const auto& [r, sets] : obs.used)
    for (const auto s : sets)
      EXPECT_EQ(s, c.search_of(r) == SearchMode::wander ? kWander : kMethodical) << "robot " << r;
}

}  // namespace
}  // namespace gremlins::mission
