#include "behavior/ideal_medium.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gremlins::behavior {
namespace {

using des::Time;

struct Fixture {
  explicit Fixture(double latency = 0.01, double loss = 0)
      : table(3, {{"c", {1, 2}}}), medium(sim, table, {latency, loss}, 42, 5) {}
  des::Simulator sim;
  TaskTable table;
  IdealMedium medium;
};

std::vector<PeerClaim> claims(Comms& c, TaskId t, Time now,
                              Time since = Time::zero() - Time::s(1000)) {
  std::vector<PeerClaim> out;
  c.claims(t, now, since, out);
  return out;
}

TEST(IdealMedium, ReaderSeesTheBoardOfTheLatestArrivedBroadcast) {
  Fixture f;
  Comms& a = f.medium.attach(0, 1.0, Time::ms(300));  // broadcasts at 0.3, 1.3, 2.3 ...
  Comms& b = f.medium.attach(1, 1.0, Time::ms(700));
  f.sim.schedule_at(Time::ms(500), [&] { a.post({1, 0, 0, 0, 0}); });
  f.sim.run_until(Time::ms(1305));
  EXPECT_TRUE(claims(b, 1, Time::ms(1305)).empty());  // the 1.3 s broadcast arrives at 1.31
  auto c = claims(b, 1, Time::ms(1310));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].peer, 0);
  EXPECT_EQ(c[0].set, 1);
  EXPECT_EQ(c[0].received, Time::ms(1310));
  EXPECT_EQ(c[0].first_heard, Time::ms(1310));
  c = claims(b, 1, Time::ms(4000));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].received, Time::ms(3310));
  EXPECT_EQ(c[0].first_heard, Time::ms(1310));
  // A robot never sees its own claim; the other task has none.
  EXPECT_TRUE(claims(a, 1, Time::ms(4000)).empty());
  EXPECT_TRUE(claims(b, 2, Time::ms(4000)).empty());
}

TEST(IdealMedium, ProgressAndNewSetsAreSeenAtTheNextBroadcast) {
  Fixture f(0);
  Comms& a = f.medium.attach(0, 1.0, Time::zero());
  Comms& b = f.medium.attach(1, 1.0, Time::zero());
  a.post({1, 0, 0, 0, 0});
  f.sim.run_until(Time::ms(2500));
  a.post({2, 0b1, 0, 0, 0});
  auto c = claims(b, 1, Time::ms(2900));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].set, 1);  // still the 2 s broadcast
  c = claims(b, 1, Time::ms(3000));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].set, 2);
  EXPECT_EQ(c[0].completed, 0b1);
  EXPECT_EQ(c[0].first_heard, Time::s(3));
  // Idle: no longer a current claim. The last board about the task (the 3 s broadcast)
  // is still a claim within the window, marked not current; silence older than `since`
  // is filtered by the reader.
  f.sim.run_until(Time::ms(3500));
  a.post({0, 0, 0, 0, 0});
  c = claims(b, 1, Time::s(4));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FALSE(c[0].current);
  EXPECT_EQ(c[0].received, Time::s(3));
  EXPECT_EQ(c[0].set, 2);
  EXPECT_EQ(c[0].first_heard, Time::s(3));
  EXPECT_TRUE(claims(b, 1, Time::s(4), Time::s(3)).empty());
  // A board showing the task again is a new activation: current, first heard anew.
  a.post({1, 0, 0, 0, 0});
  c = claims(b, 1, Time::s(5));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].current);
  EXPECT_EQ(c[0].first_heard, Time::s(4));
}

TEST(IdealMedium, DeadRobotStopsBroadcasting) {
  Fixture f(0);
  Comms& a = f.medium.attach(0, 1.0, Time::zero());
  Comms& b = f.medium.attach(1, 1.0, Time::zero());
  a.post({1, 0, 0, 0, 0});
  f.sim.run_until(Time::ms(2500));
  f.medium.kill(0);
  auto c = claims(b, 1, Time::s(6));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].received, Time::s(2));  // the last broadcast before its death
  EXPECT_TRUE(claims(b, 1, Time::s(10), Time::s(5)).empty());  // older than tau
}

TEST(IdealMedium, LossRateMatchesTheParameterAndIsIndependentOfWhoAsksWhen) {
  Fixture f(0, 0.3);
  Comms& a = f.medium.attach(0, 1.0, Time::zero());
  std::vector<Comms*> rx;
  for (RobotId r = 1; r <= 50; ++r) rx.push_back(&f.medium.attach(r, 1.0, Time::zero()));
  a.post({1, 0, 0, 0, 0});
  // A broadcast n was received by a reader iff asking right after it shows received = n.
  int got = 0, total = 0;
  std::vector<std::vector<bool>> seen(rx.size());
  for (int n = 0; n < 400; ++n) {
    for (std::size_t i = 0; i < rx.size(); ++i) {
      const auto c = claims(*rx[i], 1, Time::s(n), Time::s(n) - Time::ms(1));
      const bool ok = c.size() == 1;
      seen[i].push_back(ok);
      got += ok;
      ++total;
    }
  }
  const double p = 1.0 - static_cast<double>(got) / total;
  const double sd = std::sqrt(0.3 * 0.7 / total);
  EXPECT_NEAR(p, 0.3, 4 * sd);
  // Asking again, in another order, gives the same outcomes.
  for (std::size_t i = rx.size(); i-- > 0;)
    for (int n = 399; n >= 0; n -= 7)
      EXPECT_EQ(claims(*rx[i], 1, Time::s(n), Time::s(n) - Time::ms(1)).size() == 1,
                seen[i][static_cast<std::size_t>(n)]);
}

TEST(IdealMedium, FirstHeardSkipsLostBroadcasts) {
  Fixture f(0, 0.5);
  Comms& a = f.medium.attach(0, 1.0, Time::zero());
  Comms& b = f.medium.attach(1, 1.0, Time::zero());
  a.post({1, 0, 0, 0, 0});
  f.sim.run_until(Time::s(100));
  // first_heard is the first broadcast b received: before it, b saw nothing.
  const auto c = claims(b, 1, Time::s(100));
  ASSERT_EQ(c.size(), 1u);
  for (Time t = Time::zero(); t < c[0].first_heard; t += Time::s(1))
    EXPECT_TRUE(claims(b, 1, t).empty()) << t.to_seconds();
  EXPECT_EQ(claims(b, 1, c[0].first_heard).size(), 1u);
}

TEST(IdealMedium, RequestArrivesAfterTheLatencyOnlyAtItsAddressee) {
  Fixture f(0.25);
  Comms& a = f.medium.attach(0, 1.0, Time::zero());
  Comms& b = f.medium.attach(1, 1.0, Time::zero());
  Comms& c = f.medium.attach(2, 1.0, Time::zero());
  std::vector<Request> at_b, at_c;
  b.on_request([&](const Request& r) { at_b.push_back(r); });
  c.on_request([&](const Request& r) { at_c.push_back(r); });
  f.sim.schedule_at(Time::s(1), [&] { EXPECT_TRUE(a.send_request(1, 7, 3)); });
  EXPECT_FALSE(a.send_request(0, 1, 1));  // to itself
  EXPECT_FALSE(a.send_request(9, 1, 1));  // nobody
  f.sim.run_until(Time::s(3));
  ASSERT_EQ(at_b.size(), 1u);
  EXPECT_TRUE(at_c.empty());
  EXPECT_EQ(at_b[0].from, 0);
  EXPECT_EQ(at_b[0].to, 1);
  EXPECT_EQ(at_b[0].what, 7);
  EXPECT_EQ(at_b[0].arg, 3);
  EXPECT_EQ(at_b[0].received, Time::ms(1250));
  EXPECT_EQ(f.medium.requests_delivered(), 1u);
}

TEST(IdealMedium, RequestsToOrFromTheDeadAreDropped) {
  Fixture f(0.1);
  Comms& a = f.medium.attach(0, 1.0, Time::zero());
  Comms& b = f.medium.attach(1, 1.0, Time::zero());
  int got = 0;
  b.on_request([&](const Request&) { ++got; });
  a.on_request([&](const Request&) { ++got; });
  EXPECT_TRUE(a.send_request(1, 1, 0));
  f.medium.kill(1);  // dies before the request arrives
  f.sim.run_until(Time::s(1));
  EXPECT_EQ(got, 0);
  EXPECT_FALSE(b.send_request(0, 1, 0));
}

TEST(IdealMedium, RequestLossMatchesTheLossProbability) {
  Fixture f(0.01, 0.3);
  Comms& a = f.medium.attach(0, 1.0, Time::zero());
  Comms& b = f.medium.attach(1, 1.0, Time::zero());
  int got = 0;
  b.on_request([&](const Request&) { ++got; });
  const int n = 4000;
  for (int k = 0; k < n; ++k) a.send_request(1, 1, 0);
  f.sim.run_until(Time::s(1));
  // Binomial(4000, 0.7): mean 2800, sd 29; 5 sd either way.
  EXPECT_NEAR(got, 2800, 145);
}

}  // namespace
}  // namespace gremlins::behavior
