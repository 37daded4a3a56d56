#pragma once
// `gremlins replay TRACE -o mission.html`: one self-contained HTML page (no network; the
// page's script and styles and the packed trace of replay_pack.hpp are inline) showing the
// arena from above (stairs, footprints, heading, LED quadrants and beams, IR receivers,
// chain links, requests), the climb from the side, the TDMA frame, and a panel per robot
// (active set, motivation bars against theta, battery), with a time slider, play/pause and
// speed, redrawn at most 30 times per second. docs/trace.md "Replay" describes it.
//
// The page exposes window.gremlinsReplay: state(t) -> {t, robots: [{id, x, y, theta, set,
// set_name, fsm, power, leds, fine, ir, battery_v, charge_ah, roles, motivation}], links,
// frame, climb, ...} computed from the packed data; drawn() -> the state of the last
// drawing; seek(t); time(); range; play(); pause(); fps() (frames drawn in the last second);
// drawMs() (mean cost of the last 60 drawings, ms). The template is src/sim/replay_page.html,
// compiled into the binary.

#include <string>
#include <string_view>

namespace gremlins::replay {

// The page with `packed` (a JSON document from pack_trace) inlined. "</" in the data is
// written as "<\/" so that no string in the trace can end the script element.
std::string replay_html(std::string_view packed);

}  // namespace gremlins::replay
