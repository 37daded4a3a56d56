// alliance.reuse_claims in whole missions over the MAC: an active robot that skips the
// claims readings that can change nothing gives the same record of every ALLIANCE
// decision (motivation notes, activations, ends, claims heard), pose and result as the
// reference that reads at every update, across acquiescence rules, short psi, a death
// and team sizes.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "mission/mission.hpp"
#include "mission/observer.hpp"

namespace gremlins::mission {
namespace {

class Record final : public MissionObserver {
 public:
  void activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                 behavior::ActivationCause c) override {
    s_ << "a " << t.count_ns() << ' ' << +r << ' ' << +s << ' ' << static_cast<int>(c) << '\n';
    ++activations;
  }
  void deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                   behavior::EndCause c) override {
    s_ << "d " << t.count_ns() << ' ' << +r << ' ' << +s << ' ' << static_cast<int>(c) << '\n';
  }
  void motivation(behavior::RobotId r, behavior::SetId s, des::Time t, double m, double rate,
                  double theta, behavior::RateReason why) override {
    s_ << "m " << t.count_ns() << ' ' << +r << ' ' << +s << ' ' << m << ' ' << rate << ' ' << theta
       << ' ' << static_cast<int>(why) << '\n';
  }
  void claim_heard(behavior::RobotId r, behavior::RobotId from, behavior::SetId s,
                   des::Time t) override {
    s_ << "h " << t.count_ns() << ' ' << +r << ' ' << +from << ' ' << +s << '\n';
  }
  void pose(double t, int r, const world::Pose& p, double v, double w) override {
    s_ << "p " << t << ' ' << r << ' ' << p.p.x << ' ' << p.p.y << ' ' << p.theta << ' ' << v << ' '
       << w << '\n';
  }
  void ended(double t, const std::string& why) override { s_ << "e " << t << ' ' << why << '\n'; }
  std::ostringstream s_;
  int activations = 0;
};

std::string run(MissionConfig c, std::uint64_t seed, int& activations) {
  Record rec;
  rec.s_.precision(17);
  const MissionResult r = run_mission(c, seed, 0, &rec);
  rec.s_ << r.result << ' ' << r.docks.size() << ' ' << r.kernel_events << '\n';
  activations = rec.activations;
  return rec.s_.str();
}

MissionConfig team(int robots) {
  MissionConfig c;
  c.robots = robots;
  c.medium = MediumKind::mac;
  c.climb = false;
  c.duration_s = 500;
  return c;
}

TEST(ReuseClaimsMission, SkippingUnchangedReadsChangesNothing) {
  std::vector<MissionConfig> cases;
  cases.push_back(team(3));
  MissionConfig any = team(6);  // every claim after psi ends a set: the claims regime
  any.alliance.acquiesce = behavior::AcquiesceRule::any_claim;
  any.alliance.psi_s = behavior::PerSetValue::scalar(2);
  any.frame_scaled_alliance = false;
  cases.push_back(any);
  MissionConfig only = team(6);  // lambda_only: the quiet regime until lambda
  only.alliance.acquiesce = behavior::AcquiesceRule::lambda_only;
  only.alliance.lambda_s = behavior::PerSetValue::scalar(40);
  cases.push_back(only);
  MissionConfig death = team(8);  // a peer's claims expire after tau
  death.faults.kill_robot = 2;
  death.faults.kill_at_s = 150;
  cases.push_back(death);
  int seed = 0;
  for (const MissionConfig& base : cases) {
    ++seed;
    int act_on = 0, act_off = 0;
    const std::string on = run(base, static_cast<std::uint64_t>(seed), act_on);
    MissionConfig ref = base;
    ref.alliance.reuse_claims = false;
    const std::string off = run(ref, static_cast<std::uint64_t>(seed), act_off);
    EXPECT_GT(act_on, 0) << base.robots << " robots: ALLIANCE did something";
    EXPECT_EQ(on, off) << base.robots << " robots, seed " << seed;
  }
}

}  // namespace
}  // namespace gremlins::mission
