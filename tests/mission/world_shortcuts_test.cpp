// The world's exact shortcuts (world.shortcuts) in whole missions: with every shortcut on
// and with each switched off, a mission gives the same record of every pose, receiver
// latch, LED, bumper and coupling, and the same result.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "mission/mission.hpp"
#include "mission/observer.hpp"

namespace gremlins::mission {
namespace {

class Record final : public MissionObserver {
 public:
  void pose(double t, int r, const world::Pose& p, double v, double w) override {
    s << "p " << t << ' ' << r << ' ' << p.p.x << ' ' << p.p.y << ' ' << p.theta << ' ' << v << ' '
      << w << '\n';
  }
  void ir(double t, int r, std::uint8_t v) override {
    s << "i " << t << ' ' << r << ' ' << +v << '\n';
  }
  void leds(double t, int r, std::uint8_t q, bool f) override {
    s << "l " << t << ' ' << r << ' ' << +q << f << '\n';
  }
  void bumpers(double t, int r, const behavior::BumperState& b) override {
    s << "b " << t << ' ' << r << b.front_left << b.front_right << b.stair << '\n';
  }
  void couple(double t, int f, int l) override { s << "c " << t << ' ' << f << ' ' << l << '\n'; }
  void ended(double t, const std::string& why) override { s << "e " << t << ' ' << why << '\n'; }
  std::ostringstream s;
};

std::string run(MissionConfig c, std::uint64_t seed, int& ir_changes) {
  Record rec;
  rec.s.precision(17);
  const MissionResult r = run_mission(c, seed, 0, &rec);
  rec.s << r.result << ' ' << r.docks.size() << ' ' << r.kernel_events << '\n';
  const std::string out = rec.s.str();
  ir_changes = 0;
  for (std::size_t k = out.find("\ni "); k != std::string::npos; k = out.find("\ni ", k + 1))
    ++ir_changes;
  return out;
}

MissionConfig team(int robots, MediumKind medium) {
  MissionConfig c;
  c.robots = robots;
  c.medium = medium;
  c.climb = false;
  c.duration_s = 600;
  return c;
}

TEST(WorldShortcutsMission, SwitchingAShortcutOffChangesNothing) {
  const MissionConfig cases[] = {team(3, MediumKind::mac), team(8, MediumKind::ideal)};
  for (const MissionConfig& base : cases) {
    int ir_on = 0, ir_off = 0;
    const std::string on = run(base, 1, ir_on);
    EXPECT_GT(ir_on, 0);  // the receivers do see something
    for (int which = 0; which < 4; ++which) {
      MissionConfig c = base;
      auto& s = c.world.shortcuts;
      s.shared_polls = which == 1 || which == 2 ? s.shared_polls : false;
      s.dark_affected = which == 0 || which == 2 ? s.dark_affected : false;
      s.pose_memo = which == 0 || which == 1 ? s.pose_memo : false;
      EXPECT_EQ(run(c, 1, ir_off), on) << base.robots << " robots, case " << which;
    }
  }
}

}  // namespace
}  // namespace gremlins::mission
