#include "sim/experiments/alliance_params.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::sim {

namespace {

// "[k]", built without the literal + std::string form that GCC 12 misreports under
// -Werror=restrict.
std::string at_index(std::size_t k) {
  std::string s("[");
  s += std::to_string(k);
  s += ']';
  return s;
}

const char* const kPerSetType = "number | [number per set] | [[number per set] per robot]";

PerSetValue parse_per_set(const Json& v, const ConfigSource& src, const std::string& path) {
  const std::string expected = "a number, a list of numbers or a list of lists of numbers";
  auto number = [&](const Json& x, const std::string& p) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) src.fail(p, "a finite number", &x);
    return x.get<double>();
  };
  PerSetValue out;
  if (v.is_number()) return PerSetValue::scalar(number(v, path));
  if (!v.is_array() || v.empty()) src.fail(path, expected, &v);
  if (v[0].is_array()) {
    for (std::size_t r = 0; r < v.size(); ++r) {
      const std::string rp = path + "[" + std::to_string(r) + "]";
      if (!v[r].is_array() || v[r].empty()) src.fail(rp, "a non-empty list of numbers", &v[r]);
      std::vector<double> row;
      for (std::size_t k = 0; k < v[r].size(); ++k)
        row.push_back(number(v[r][k], rp + "[" + std::to_string(k) + "]"));
      out.rows.push_back(std::move(row));
    }
    return out;
  }
  std::vector<double> row;
  for (std::size_t k = 0; k < v.size(); ++k)
    row.push_back(number(v[k], path + "[" + std::to_string(k) + "]"));
  out.rows.push_back(std::move(row));
  return out;
}

Json emit_per_set(const PerSetValue& p) {
  if (p.rows.empty()) return Json(nullptr);
  if (p.rows.size() == 1 && p.rows[0].size() == 1) return Json(p.rows[0][0]);
  if (p.rows.size() == 1) return Json(p.rows[0]);
  return Json(p.rows);
}

void per_set(Schema<AllianceConfig>& s, const std::string& key, PerSetValue AllianceConfig::*m,
             const std::vector<std::string>& derived, const std::string& unit,
             const std::string& meaning) {
  const bool d = std::find(derived.begin(), derived.end(), key) != derived.end();
  const PerSetValue def = d ? PerSetValue{} : AllianceConfig{}.*m;
  s.custom(
      key, m, def, kPerSetType, unit, d ? "> 0; default derived by the experiment" : "> 0",
      [d](const Json& v, const ConfigSource& src, const std::string& path) {
        if (d && v.is_null()) return PerSetValue{};
        return parse_per_set(v, src, path);
      },
      emit_per_set, meaning);
}

// An enum choice whose default is the variant's (refined or thesis), declared after
// "variant".
template <class E>
void by_variant(Schema<AllianceConfig>& s, const std::string& key, E AllianceConfig::*member,
                E refined, E thesis, std::vector<std::pair<std::string, E>> options,
                const std::string& meaning) {
  using C = AllianceConfig;
  const auto name = [options](E e) {
    for (const auto& [n, v] : options)
      if (v == e) return n;
    return std::string("?");
  };
  const std::string doc =
      std::string("the variant's: ") + name(refined) + " (refined), " + name(thesis) + " (thesis)";
  std::vector<std::string> names;
  for (const auto& o : options) names.push_back(o.first);
  const std::string expected = Schema<C>::one_of(names);
  s.custom_derived<E>(
      key, member,
      [refined, thesis](const C& c) { return c.variant == "thesis" ? thesis : refined; }, Json(doc),
      "string", "", expected,
      [options, expected, names](const Json& v, const ConfigSource& src, const std::string& path) {
        if (v.is_string())
          for (const auto& [n, e] : options)
            if (n == v.get<std::string>()) return e;
        const std::string near = v.is_string() ? nearest_key(v.get<std::string>(), names) : "";
        src.fail(path, near.empty() ? expected : expected + " (did you mean \"" + near + "\"?)",
                 &v);
        return E{};
      },
      [name](E e) { return Json(name(e)); }, meaning);
}

}  // namespace

Schema<AllianceConfig> alliance_schema(const std::vector<std::string>& derived) {
  using C = AllianceConfig;
  using behavior::Readings;
  const C d;
  Schema<C> s;
  s.shared();
  s.choice("variant", &C::variant, d.variant, {"refined", "thesis"},
           "preset for the readings below, acquiesce and class_weights where the file does not "
           "set them: \"thesis\" is 3.2.2 / 5.3.2 as printed (phi_from task, reset "
           "once_per_peer, progress_divisor max_one_gamma, claims window, acquiesce any_claim, "
           "class_weights 1: 5.3.2 \"all of the coefficients ... are set to unity\"); "
           "\"refined\" is the reading fitted to figure 7.8 (docs/behavior.md, \"Readings\")");
  by_variant<behavior::PhiFrom>(
      s, "phi_from", &C::phi_from, Readings::refined().phi_from, Readings::thesis().phi_from,
      {{"task", behavior::PhiFrom::task}, {"set", behavior::PhiFrom::set}},
      "where phi counts from: \"task\" (3.2.2: comm_received(i,k,j,0,t-phi) from the peer's "
      "first board about the class in this task instance) or \"set\" (from the first board "
      "showing the peer in its current set: each stage slows us for another phi)");
  by_variant<behavior::ResetRule>(
      s, "reset", &C::reset, Readings::refined().reset, Readings::thesis().reset,
      {{"once_per_peer", behavior::ResetRule::once_per_peer},
       {"per_set", behavior::ResetRule::per_set}},
      "impatience_reset: \"once_per_peer\" (3.2.2: \"only valid once for each robot r_k\", "
      "once per peer and task instance) or \"per_set\" (once per peer, set and instance: each "
      "new stage of the peer reassures us)");
  by_variant<behavior::ProgressDivisor>(
      s, "progress_divisor", &C::progress_divisor, Readings::refined().divisor,
      Readings::thesis().divisor,
      {{"max_one_gamma", behavior::ProgressDivisor::max_one_gamma},
       {"one_plus_gamma", behavior::ProgressDivisor::one_plus_gamma}},
      "delta_slow is divided by max(1, gamma) (5.3.2: gamma as printed, 1 before the first "
      "completion) or by 1 + gamma");
  by_variant<behavior::ClaimRule>(
      s, "claims", &C::claims, Readings::refined().claims, Readings::thesis().claims,
      {{"window", behavior::ClaimRule::window},
       {"latest_board", behavior::ClaimRule::latest_board}},
      "a peer claims the task while a board of it about the task arrived within tau "
      "(\"window\", 3.2.2's comm_received as printed) or, in addition, its latest board "
      "still shows the task (\"latest_board\")");
  s.number("rate_spread", &C::rate_spread, d.rate_spread, Bounds::between(0, 10), "1",
           "per-robot rates (7.2: \"Robot 2 was programmed with the fastest motivational "
           "rate\"): robot r's delta_fast and delta_slow are multiplied by (1 + rate_spread)^"
           "(2u - 1), u ~ U(0, 1) from the stream alliance/rate-spread/<r> (log-uniform between "
           "1 / (1 + rate_spread) and 1 + rate_spread); 0: identical rates");
  per_set(s, "theta", &C::theta, derived, "1", "threshold of activation theta_ij");
  per_set(s, "delta_fast_per_s", &C::delta_fast, derived, "1/s",
          "impatience rate delta_fast_ij while nobody performs the task");
  per_set(s, "delta_slow_per_s", &C::delta_slow, derived, "1/s",
          "impatience rate delta_slow_ij while a peer performs it (divided by gamma_eff)");
  per_set(s, "phi_s", &C::phi_s, derived, "s",
          "phi_ij: a peer heard in its current set for longer than this no longer slows us");
  per_set(s, "psi_s", &C::psi_s, derived, "s",
          "psi_ij: time in a set after which the robot yields it to a peer claiming the task");
  per_set(s, "lambda_s", &C::lambda_s, derived, "s",
          "lambda_ij: time in a set after which the robot gives it up regardless");
  s.custom_derived<std::vector<double>>(
      "class_weights", &C::class_weights,
      [](const C& c) {
        return c.variant == "thesis" ? std::vector<double>{1.0} : C{}.class_weights;
      },
      Json("the variant's: 0.1 (refined), 1 (thesis)"), "number | [number per class set]", "1",
      ">= 0",
      [](const Json& v, const ConfigSource& src, const std::string& path) {
        const PerSetValue p = parse_per_set(v, src, path);
        if (p.rows.size() != 1) src.fail(path, "a number or one list of numbers", &v);
        for (std::size_t k = 0; k < p.rows[0].size(); ++k)
          if (p.rows[0][k] < 0) {
            const Json got = p.rows[0][k];
            src.fail(path + (v.is_array() ? at_index(k) : std::string()), "a weight >= 0", &got);
          }
        return p.rows[0];
      },
      [](const std::vector<double>& w) { return w.size() == 1 ? Json(w[0]) : Json(w); },
      "progression weights k_n of the class's sets: gamma_eff = 1 + sum of k_n completed");
  s.custom(
      "delta_slow_by_peer_per_s", &C::delta_slow_by_peer, d.delta_slow_by_peer,
      "object {peer id: rate}", "1/s", "rates > 0",
      [](const Json& v, const ConfigSource& src, const std::string& path) {
        if (!v.is_object()) src.fail(path, "an object {\"<peer id>\": rate}", &v);
        std::map<int, double> out;
        for (auto it = v.begin(); it != v.end(); ++it) {
          const std::string kp = path + "." + it.key();
          char* end = nullptr;
          const long id = std::strtol(it.key().c_str(), &end, 10);
          if (it.key().empty() || *end != '\0' || id < 0 || id > 65534) {
            const Json got = it.key();
            src.fail(kp, "a peer id 0..65534 as the key", &got);
          }
          if (!it->is_number() || !(it->get<double>() > 0)) src.fail(kp, "a rate > 0", &*it);
          out[static_cast<int>(id)] = it->get<double>();
        }
        return out;
      },
      [](const std::map<int, double>& m) {
        Json o = Json::object();
        for (const auto& [k, v] : m) o[std::to_string(k)] = v;
        return o;
      },
      "delta_slow of every set while that peer performs the task (overrides delta_slow)");
  s.number("tau_s", &C::tau_s, d.tau_s, Bounds::above(0), "s",
           "tau_i: a peer silent this long is taken as gone");
  s.number("rho_s", &C::rho_s, d.rho_s, Bounds::above(0), "s",
           "rho_i: board broadcast period (ideal medium; the MAC sends once per frame)");
  s.number("update_period_s", &C::update_period_s, d.update_period_s, Bounds::above(0), "s",
           "motivations are updated this often (random phase per robot)");
  by_variant<behavior::AcquiesceRule>(
      s, "acquiesce", &C::acquiesce, behavior::AcquiesceRule::later_claims,
      behavior::AcquiesceRule::any_claim,
      {{"later_claims", behavior::AcquiesceRule::later_claims},
       {"any_claim", behavior::AcquiesceRule::any_claim},
       {"lambda_only", behavior::AcquiesceRule::lambda_only}},
      "which claims make an active robot yield after psi: only takeovers (ties within "
      "tau: the higher id yields), any claim (the thesis's formula as printed), or none "
      "(only lambda ends a set; for an arbitrated task)");
  s.boolean("post_levels", &C::post_levels, d.post_levels,
            "post the 8-bit impatience / acquiescence levels on the board (telemetry)");
  s.boolean("event_driven", &C::event_driven, d.event_driven,
            "update a motivation only where an input changes or it reaches theta (exact: the "
            "same results and traces as false, the reference that updates every "
            "update_period_s; used where the medium and sensing can say when inputs change)");
  s.boolean("reuse_claims", &C::reuse_claims, d.reuse_claims,
            "an active robot skips re-reading claims unchanged since its last reading where "
            "that reading can change nothing (exact: the same results and traces as false, "
            "the reference that reads at every update; used over the MAC, whose boards "
            "mostly repeat)");
  return s;
}

void check_alliance(const AllianceConfig& c, std::size_t robots, std::size_t sets,
                    const ConfigSource& src, const std::string& base) {
  const auto key = [&](const std::string& k) { return join_path(base, k); };
  struct Named {
    const char* key;
    const PerSetValue* v;
    bool time;
  };
  const Named all[] = {{"theta", &c.theta, false},
                       {"delta_fast_per_s", &c.delta_fast, false},
                       {"delta_slow_per_s", &c.delta_slow, false},
                       {"phi_s", &c.phi_s, true},
                       {"psi_s", &c.psi_s, true},
                       {"lambda_s", &c.lambda_s, true}};
  for (const auto& n : all) {
    const PerSetValue& v = *n.v;
    if (v.is_default()) continue;
    if (v.rows.size() != 1 && v.rows.size() != robots) {
      const Json got = v.rows;
      src.fail(key(n.key), "one row per robot (" + std::to_string(robots) + " rows)", &got);
    }
    for (std::size_t r = 0; r < v.rows.size(); ++r) {
      const std::string rp = key(n.key) + (v.rows.size() == 1 ? std::string() : at_index(r));
      if (v.rows[r].size() != 1 && v.rows[r].size() != sets) {
        const Json got = v.rows[r];
        src.fail(rp, "one value or one per behaviour set (" + std::to_string(sets) + ")", &got);
      }
      for (std::size_t k = 0; k < v.rows[r].size(); ++k) {
        if (!(v.rows[r][k] > 0)) {
          const Json got = v.rows[r][k];
          src.fail(rp + (v.rows[r].size() == 1 ? std::string() : at_index(k)),
                   "a value > 0 (a non-positive rate, threshold or time is contradictory)", &got);
        }
        if (n.time && !time_bounds(Bounds::above(0)).contains(v.rows[r][k])) {
          const Json got = v.rows[r][k];
          src.fail(rp + (v.rows[r].size() == 1 ? std::string() : at_index(k)),
                   "a time " + time_bounds(Bounds::above(0)).describe() + " s", &got);
        }
      }
    }
  }
  if (!c.psi_s.is_default() && !c.lambda_s.is_default()) {
    for (std::size_t r = 0; r < robots; ++r)
      for (std::size_t j = 0; j < sets; ++j)
        if (c.psi_s.at(r, j) > c.lambda_s.at(r, j)) {
          const Json got = c.psi_s.at(r, j);
          src.fail(key("psi_s"),
                   "psi_s <= lambda_s (robot " + std::to_string(r) + ", set " +
                       std::to_string(j + 1) + ": lambda_s is " +
                       format_number(c.lambda_s.at(r, j)) + "; a robot cannot yield later " +
                       "than it gives up)",
                   &got);
        }
  }
  if (c.update_period_s > c.tau_s) {
    const Json got = c.update_period_s;
    src.fail(key("update_period_s"),
             "update_period_s <= tau_s (" + format_number(c.tau_s) +
                 " s): a robot must look at its peers at least once per tau",
             &got);
  }
  for (const auto& [peer, rate] : c.delta_slow_by_peer)
    if (static_cast<std::size_t>(peer) >= robots) {
      const Json got = peer;
      src.fail(key("delta_slow_by_peer_per_s"),
               "peer ids below the team size " + std::to_string(robots), &got);
    }
}

}  // namespace gremlins::sim
