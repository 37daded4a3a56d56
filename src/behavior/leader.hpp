#pragma once
// Behaviour set leader (thesis 5.3.1 steps 1 and 10): the docking leader lights all four
// quadrants and calls for a partner (its board shows this set: the assembly reads the
// caller's id from it), switches its quadrants as a partner requests (quadrant mask,
// fine LED, attempt over), and goes dark when relieved: a robot docked behind it is the
// new docking leader. It never ends by itself.
//
// With sets.leader_arbitrates (default off) the leader serves one partner at a time
// (5.3.1: it "answers the queries of the docking robot until it has docked"). The first
// robot whose "partner found" arrives while none is served becomes the partner and is
// answered "accept" (determine-relative-position waits for it before the robot moves).
// Another robot's "partner found" that arrives within theta / delta_slow of the class's
// entry set (at least the ALLIANCE tau) of the partner's is a simultaneous claim: the
// leader answers "busy" and that robot leaves the docking class. One that arrives later
// is a takeover (an observer could have grown impatient with the partner): it becomes the
// partner, and the old one is answered "busy" and yields. Requests of a robot that is not
// the partner are otherwise ignored, "busy" is said once per robot and partner, only
// "partner found" claims a free leader, and the partner's "attempt over" frees it. The
// thesis names neither "busy" nor "accept"; off, every claimant is answered and
// acquiescence alone sorts them out. It is off because at 30 robots it did not shorten
// the docking (docs/behavior.md, "Leader arbitration", has the counts).

#include <vector>

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class Leader final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void request(RobotId from, MissionRequest what, int arg) override;
  // The new docking leader has taken over: the set completes.
  void relieve() { complete(); }
  // The partner being served (arbitration on), if any.
  bool serving() const { return serving_; }
  RobotId partner() const { return partner_; }

 protected:
  void start() override;
  void stop() override;

 private:
  // Arbitration: true if the request is to be answered.
  bool admit(RobotId from, MissionRequest what);
  void serve(RobotId r);
  void tell_busy(RobotId r);

  bool serving_ = false;
  RobotId partner_ = 0;
  des::Time served_since_;
  std::vector<RobotId> told_busy_;  // answered "busy" since the partner was served
};

}  // namespace gremlins::behavior
