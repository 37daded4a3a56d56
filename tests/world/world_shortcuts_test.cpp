// The world's exact shortcuts (world::ShortcutParams) against their reference paths: two
// worlds, one with every shortcut on and one with one switched off (or all), take the same
// random commands, LEDs and listening masks, and must give bit-identical poses,
// visibility, affected lists and motion predictions at every step.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "world/world.hpp"

namespace gremlins::world {
namespace {

struct Counts {
  int visible_bits = 0;  // receivers seen, over all polls
  int dark_lists = 0;    // affected_by optical lists of the chain alone with emitters on
  int predictions = 0;
};

// Runs the same random scene on `a` and `b`, comparing after every operation.
Counts compare(World& a, World& b, std::uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = a.size();
  const double side = a.arena().side();
  for (int i = 0; i < n; ++i) {
    const Pose p{{0.2 + (side - 0.4) * u(rng), 0.2 + (side - 0.4) * u(rng)}, 6.28 * u(rng)};
    a.place(i, p, 0);
    b.place(i, p, 0);
  }
  Counts c;
  double t = 0;
  std::vector<int> am, ao, bm, bo;
  for (int s = 0; s < steps; ++s) {
    t += 0.05 * u(rng);
    const int id = static_cast<int>(u(rng) * n) % n;
    const double what = u(rng);
    if (what < 0.5) {
      const double v = u(rng) < 0.3 ? 0 : 0.15 * (2 * u(rng) - 1);
      const double w = u(rng) < 0.4 ? 0 : 2 * (2 * u(rng) - 1);
      EXPECT_EQ(a.set_motion(id, t, v, w), b.set_motion(id, t, v, w));
    } else if (what < 0.6) {
      a.stop(id, t);
      b.stop(id, t);
    } else if (what < 0.7) {
      // Few emitters at a time, so that robots far from all of them are common.
      LedState l;
      if (u(rng) < 0.3) l.quadrants = static_cast<std::uint8_t>(1 + u(rng) * 15);
      l.fine = u(rng) < 0.1;
      a.set_leds(id, l);
      b.set_leds(id, l);
    } else if (what < 0.75) {
      const auto mask = static_cast<std::uint8_t>(u(rng) * 16);
      a.set_listening(id, mask);
      b.set_listening(id, mask);
    }
    a.affected_by(id, t, am, ao);
    b.affected_by(id, t, bm, bo);
    EXPECT_EQ(am, bm) << "step " << s;
    EXPECT_EQ(ao, bo) << "step " << s;
    bool lit = false;
    for (int k = 0; k < n; ++k) lit = lit || a.leds(k).any();
    if (lit && ao.size() == a.chain(a.root(id)).size()) ++c.dark_lists;
    for (int k = 0; k < n; ++k) {
      const Pose pa = a.pose(k, t), pb = b.pose(k, t);
      EXPECT_EQ(pa.p.x, pb.p.x);
      EXPECT_EQ(pa.p.y, pb.p.y);
      EXPECT_EQ(pa.theta, pb.theta);
      const std::uint8_t va = a.visible(k, t), vb = b.visible(k, t);
      EXPECT_EQ(va, vb) << "step " << s << " robot " << k;
      for (int r = 0; r < 4; ++r) c.visible_bits += (va >> r) & 1;
    }
    for (int k : am) {
      const WorldEvent ea = a.next_motion_event(k, t), eb = b.next_motion_event(k, t);
      EXPECT_EQ(ea.t, eb.t);
      EXPECT_EQ(ea.before, eb.before);
      EXPECT_EQ(ea.kind, eb.kind);
      ++c.predictions;
    }
  }
  return c;
}

WorldParams with(bool polls, bool dark, bool memo) {
  WorldParams p;
  p.shortcuts.shared_polls = polls;
  p.shortcuts.dark_affected = dark;
  p.shortcuts.pose_memo = memo;
  return p;
}

TEST(WorldShortcuts, EachShortcutGivesTheReferenceResults) {
  const WorldParams on = with(true, true, true);
  const WorldParams offs[] = {with(false, true, true), with(true, false, true),
                              with(true, true, false), with(false, false, false)};
  for (const WorldParams& off : offs) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      World a(on, 40), b(off, 40);
      const Counts c = compare(a, b, seed, 300);
      // The scenes exercise what the shortcuts skip: receivers that see, lists made
      // without the wide query, and predictions.
      EXPECT_GT(c.visible_bits, 0);
      EXPECT_GT(c.dark_lists, 0);
      EXPECT_GT(c.predictions, 100);
    }
  }
}

}  // namespace
}  // namespace gremlins::world
