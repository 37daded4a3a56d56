#pragma once
// One robot's medium access control: AR-TDMA with leader election, joining, polling and
// failure detection (thesis section 5.4.2, figures 5.17 and 5.18), the sync_assigned
// alternative (params.hpp), and the sign-board store (section 5.4.1).
//
// Roles and rules (docs/mac.md discusses each; * = not in the thesis):
//   off --power_on--> listening: listen for turn_on + listen_s + U{0..K-1} sync slots*.
//   listening: any valid MAC packet means a team exists -> joining. Timer -> leader.
//   leader (ar_tdma): frames of sync | (poll, reply) per member | join query, join slot |
//     data slots (the leader's own first, then members that answered "has data", in poll
//     order; poll k carries the index of the data slot its target gets). A member whose
//     poll went unanswered (no valid reply) missed_polls times in a row is removed.
//     * An unanswered poll still reserves the data slot it announced: the reply may have
//     been lost on the way to the leader while its sender goes on to use that slot
//     (without this, two robots share a slot and the last data slot overlaps the next
//     sync). A join
//     reply adds its sender to the polls of the next frame (first valid reply only).
//   leader (sync_assigned): frames of sync (announces one accepted joiner and its slot,
//     one removed member, the slot count) | data slot 0 (leader), 1..S (members) | join
//     slot. A member silent in its slot missed_polls frames in a row is removed.
//   * a leader without members, or elected less than new_leader_jitter_frames frames
//     ago, ends each frame with an idle of U{0..lone_jitter_slots-1}
//     sync slots, so that two lone leaders whose frames overlap exactly (they then never
//     hear each other: half duplex) drift apart;
//   * a leader that stays without members for lone_relinquish_frames frames goes back
//     to listening, its claim window doubled each time (reset once it has a member or
//     follows): after a mass power-up many lone leaders can jam each other so that no
//     packet ever decodes and nobody yields;
//   * a follower (ar_tdma) that hears the sync of another leader announcing more members
//     than its own leader's (or as many, with a higher id) follows that leader;
//   * dual leaders: a leader that receives a sync or join query of another leader that
//     announces more members (or as many, with a higher id) yields (becomes a joiner): the
//     smaller team yields, so a late lone claimant never dissolves a large team.
//   * listening after a leader's death (ar_tdma): members claim in the order of the last
//     poll list (rank r waits listen_s + r sync slots); at power-up a listener that hears
//     a packet it cannot use starts listening again with its claim window doubled, and
//     no claim is made while a carrier is on the air (Radio::carrier_sensed).
//   * join slots (ar_tdma): one per frame (JoinScheme::thesis), k per frame sized from
//     the last frame's outcomes, with a participation probability (adaptive, params.hpp),
//     or K per frame in bursts of at most join_slots_max, each after its own join query,
//     sized for joins per second of frame (bursts, the default); the join query announces
//     them (and the bursts that follow). A member that leaves (leave()) sends a leave request
//     in a join slot (thesis figure 4.5) and the leader drops it at once.
//   joining: answers a join query (after its backoff) with a join reply. ar_tdma: being
//     polled makes it a follower; reaching the next join query unpolled is a failed join.
//     sync_assigned: its id in a sync's accept field makes it a follower; otherwise the
//     next sync after a reply is a failed join. * A failed join draws a binary
//     exponential backoff over join slots (params.hpp). No valid packet for listen_s ->
//     listening.
//   follower: answers polls / sends its data in its slot at arrival + turnaround + guard
//     (slot_timing.hpp). ar_tdma: a frame whose sync it heard but in which it was not
//     polled before the join query means it was removed -> joining (it answers that
//     query). sync_assigned: removed_id == self or its slot beyond the slot count ->
//     joining. * No sync from its leader for missed_syncs x the longest frame of the
//     announced team size -> leader lost -> listening with K = max(claim_slots_min,
//     claim_slots_per_member x team size); * with adopt_team the new leader polls the
//     members it heard polled in the old leader's last frame.
//   Every role stores the latest sign-board of each peer whose data packet it receives.
// Packets that the PHY flags corrupt or that fail decode() are ignored, and so are
// messages whose ids or counts lie outside the fleet (MacParams::fleet_size): wire data
// never sizes memory or a timer. A follower answers polls only inside a frame whose sync
// it heard from its own leader.
//
// Member definitions: mac.cpp (construction, power, sending, receive and dispatch),
// mac_sign_boards.cpp (board store, requests), mac_election.cpp (listening, claims, role
// changes), mac_follower.cpp (joining, follower), mac_leader.cpp (leader receive, frame
// start and end), mac_ar_tdma.cpp and mac_sync_assigned.cpp (the slots of a leader's frame).

#include <cstdint>
#include <deque>
#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mac/messages.hpp"
#include "mac/observer.hpp"
#include "mac/params.hpp"
#include "mac/radio.hpp"
#include "mac/sign_board.hpp"
#include "mac/slot_timing.hpp"

namespace gremlins::mac {

enum class Role : std::uint8_t { off, listening, joining, follower, leader };
const char* role_name(Role r);

struct MacStats {
  std::uint64_t frames = 0;  // frames run as leader
  std::uint64_t packets_received = 0;
  std::uint64_t packets_rejected = 0;  // corrupt or failed decode
  std::uint64_t phantoms_ignored = 0;  // decoded with no carrier in range (ignore_phantoms)
  std::uint64_t joins_sent = 0;
  std::uint64_t boards_sent = 0;
  std::uint64_t requests_sent = 0;
  std::uint64_t requests_received = 0;  // addressed to this robot
  std::uint64_t requests_dropped = 0;   // queue full (MacParams::request_queue)
};

class Mac final : public SignBoardView {
 public:
  Mac(des::Simulator& sim, Radio& radio, RobotId id, const MacParams& p, const SlotTiming& t,
      des::Engine rng, MacObserver* observer = nullptr);
  Mac(const Mac&) = delete;
  Mac& operator=(const Mac&) = delete;

  void power_on();
  // Warm start (experiments that study a steady team skip the election): the radio is
  // powered and the robot is already leader of `members` (first frame after the radio's
  // turn-on time) or a follower of `leader` (sync_assigned: in member slot `slot`, 1..).
  void start_as_leader(const std::vector<RobotId>& members);
  void start_as_follower(RobotId leader, std::uint32_t team_size, std::uint32_t slot);
  // The robot dies (or is switched off): silent at once, all timers cancelled.
  void power_off();
  // The robot leaves its team: a follower (ar_tdma) sends a leave request in one of its
  // leader's next join slots and then switches off; any other role switches off at once
  // (a leader's team treats that as its death).
  void leave();
  // Hands the leader role to member `to` (ar_tdma leader only; returns false otherwise,
  // or if `to` is not a member). No message of the thesis does this, so it is built from
  // the re-election: the next frame polls `to` first, which puts it first in the poll
  // list every follower keeps; after that frame this robot stops leading and listens.
  // The followers' sync deadline fires (missed_syncs frames), they claim in poll order,
  // `to` claims first, and this robot, whose claim is put off behind every ranked one,
  // joins the new team. Cost: one failure-detection latency plus listen_s.
  bool hand_over(RobotId to);

  RobotId id() const { return id_; }
  Role role() const { return role_; }
  // The leader this robot follows (its own id when leader); layout().none() if none.
  RobotId leader() const { return leader_; }
  // Leader only: the team in poll order (ar_tdma) or slot order (sync_assigned).
  std::vector<RobotId> members() const;
  const MacStats& stats() const { return stats_; }
  const Layout& layout() const { return layout_; }
  const SlotTiming& timing() const { return t_; }

  // SignBoardView
  void post(const SignBoard& b) override;
  const SignBoard& own() const override { return own_; }
  std::optional<BoardCopy> latest(RobotId peer) const override;
  std::vector<RobotId> peers() const override;
  void set_receive_hook(ReceiveHook hook) override { hook_ = std::move(hook); }

  // Addressed requests (MacParams::request_fields): queues a request to `r.to`, sent in
  // this robot's next data slots (first in, first out, request_fields per slot; a robot
  // with a request pending asks for a data slot). Nothing is acknowledged: a request in
  // a lost packet is lost. Returns false (and counts it) when the queue is full, or when
  // the layout has no request fields.
  bool request(const MacRequest& r);
  std::size_t requests_pending() const { return requests_.size(); }
  // Called with (sender, request, receive time) for every request addressed to this
  // robot, in the order they arrive.
  using RequestHook = std::function<void(RobotId, const MacRequest&, des::Time)>;
  void set_request_hook(RequestHook hook) { request_hook_ = std::move(hook); }

 private:
  void receive(const RadioPacket& p);
  void rejected(des::Time at);
  bool in_fleet(const Message& m) const;
  std::uint32_t fleet() const;
  void arm_claim(des::Time extra);
  void claim();
  std::int64_t join_slot_of(des::Time at) const;
  // From the end of join query q's slot to the end of its frame's join phase: q's slots
  // and the bursts after it (full bursts of join_slots_max slots, each after a query).
  des::Time join_phase_left(const Message& q) const;
  void open_join_burst(std::int64_t left);
  void update_join_slots(int successes, int collisions);
  void dispatch(const Message& m, des::Time at);
  void store_board(const Message& m, des::Time at);
  void send(const Message& m);
  void send_at(des::Time t, const Message& m);
  void cancel_all();
  void start_listen(std::size_t members_known, des::Time extra, int rank = -1,
                    std::size_t ranked = 0);
  void become_leader();
  void become_joiner();
  void become_follower(RobotId leader);
  void leader_lost();
  void arm_leader_deadline(std::uint32_t team_size);
  // Succession rule (ar_tdma): a follower whose leader's sync is overdue by more than one
  // longest frame (it missed at least one) follows a sync from `claimant` if the claimant
  // is in its leader's poll list: that teammate declared the leader lost first (it missed
  // an earlier sync) and leads the adopted team, in which this follower is polled.
  // Without it the follower ignored the smaller adopted team (it does not count the dead
  // leader), missed its polls and was removed, then lost the dead leader and rejoined.
  bool successor(RobotId claimant) const;
  void arm_joiner_deadline();
  bool want_data();
  void join_failed();
  void maybe_join(des::Time slot_start, const Message& query);
  // leader, ar_tdma
  void start_frame();
  void poll_next();
  void poll_done();
  void join_done();
  void end_frame();
  // leader, sync_assigned
  void sa_data_done();
  void sa_join_done();
  // per-role receive handlers
  void on_joining(const Message& m, des::Time at);
  void on_follower(const Message& m, des::Time at);
  void on_leader(const Message& m, des::Time at);

  des::Simulator& sim_;
  Radio& radio_;
  RobotId id_;
  MacParams p_;
  SlotTiming t_;
  Layout layout_;
  des::Engine rng_;
  MacObserver* obs_;
  MacStats stats_;

  Role role_ = Role::off;
  RobotId leader_;
  des::EventId timer_, deadline_, tx_event_;
  Message pending_;
  std::vector<std::uint8_t> buf_;

  // leader
  struct Member {
    RobotId id;
    int misses = 0;
    bool announced = true;  // sync_assigned: accept already sent in a sync
    bool heard = false;     // sync_assigned: data received this frame
  };
  std::vector<Member> members_;  // ar_tdma: poll order; sync_assigned: index = slot - 1
  des::Time frame_start_;
  std::uint8_t seq_ = 0;
  int jitter_frames_ = 0;
  int lone_frames_ = 0;
  int relinquished_ = 0;
  std::size_t poll_i_ = 0;
  std::uint32_t grants_ = 0;
  bool leader_data_ = false;
  RobotId expecting_;
  bool got_reply_ = false;
  bool reply_has_data_ = false;
  bool join_open_ = false;
  RobotId join_heard_;  // sync_assigned
  // ar_tdma join phase: its bursts (slot 0 of each, the index of that slot in the frame's
  // join slots, the burst's slots); per slot the first valid reply and whether an
  // unusable packet arrived in it
  struct JoinWindow {
    des::Time start;
    std::int64_t offset = 0, slots = 0;
  };
  std::vector<JoinWindow> join_windows_;
  std::vector<RobotId> join_slot_heard_;
  std::vector<bool> join_slot_collided_;
  std::uint32_t join_k_ = 1;
  std::uint8_t join_permit_ = 255;
  double backlog_ = 0;
  std::deque<std::pair<RobotId, std::uint32_t>> accept_q_;
  std::deque<RobotId> removed_q_;

  // follower / joiner
  bool in_frame_ = false;  // heard this frame's sync
  bool polled_ = false;
  std::uint32_t team_size_ = 0;  // members announced in the last sync / join query
  std::uint32_t my_slot_ = 0;    // sync_assigned
  std::int64_t data_slot_ = -1;  // ar_tdma: granted data slot this frame
  std::vector<RobotId> heard_polls_, last_polls_;
  des::Time last_sync_;  // a follower: when its leader's last sync arrived
  bool awaiting_ = false;
  int fails_ = 0;
  int skip_ = 0;
  RobotId join_target_;
  des::Time join_phase_end_;  // joiner: end of the join phase it answered or declined
  // listening
  int rank_ = -1;             // claim rank after a leader's death, -1: random claim slot
  int poll_rank_ = -1;        // follower: position in the leader's poll list
  int polls_after_own_ = -1;  // follower: polls heard after its own in this frame
  std::size_t ranked_ = 0;
  std::size_t listen_known_ = 0;
  int defer_ = 0;  // power-up listens restarted by unusable packets
  bool leaving_ = false;
  RobotId handover_to_ = 0;     // valid while handing_over_
  bool handing_over_ = false;   // hand_over(): poll handover_to_ first, then step down
  bool stepping_down_ = false;  // this frame is the last one led before the hand-over

  // sign-boards
  SignBoard own_;
  bool dirty_ = true;
  int frames_since_sent_ = 0;
  std::vector<BoardCopy> copies_;
  std::vector<bool> have_;
  ReceiveHook hook_;
  // addressed requests
  std::deque<MacRequest> requests_;
  RequestHook request_hook_;
};

}  // namespace gremlins::mac
