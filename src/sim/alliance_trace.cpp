#include "sim/alliance_trace.hpp"

namespace gremlins::sim {

namespace {
void head(std::string& b, des::Time t, const char* ev, behavior::RobotId r) {
  b.clear();
  b += "{\"t\":";
  append_trace_number(b, t.to_seconds());
  b += ",\"ev\":\"";
  b += ev;
  b += "\",\"robot\":";
  b += std::to_string(r);
}
}  // namespace

void AllianceTrace::activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                              behavior::ActivationCause c) {
  head(buf_, t, "activate", r);
  buf_ += ",\"set\":" + std::to_string(s) + ",\"cause\":\"" + behavior::cause_name(c) + "\"}";
  w_.line(buf_);
}

void AllianceTrace::deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                                behavior::EndCause c) {
  head(buf_, t, "deactivate", r);
  buf_ += ",\"set\":" + std::to_string(s) + ",\"cause\":\"" + behavior::cause_name(c) + "\"}";
  w_.line(buf_);
}

void AllianceTrace::motivation(behavior::RobotId r, behavior::SetId s, des::Time t, double m,
                               double rate, double theta, behavior::RateReason reason) {
  head(buf_, t, "motivation", r);
  buf_ += ",\"set\":";
  buf_ += std::to_string(s);
  buf_ += ",\"m\":";
  append_trace_number(buf_, m);
  buf_ += ",\"rate\":";
  append_trace_number(buf_, rate);
  buf_ += ",\"theta\":";
  append_trace_number(buf_, theta);
  buf_ += ",\"reason\":\"";
  buf_ += behavior::reason_name(reason);
  buf_ += "\"}";
  w_.line(buf_);
}

void AllianceTrace::claim_heard(behavior::RobotId receiver, behavior::RobotId sender,
                                behavior::SetId s, des::Time t) {
  head(buf_, t, "board", receiver);
  buf_ += ",\"from\":" + std::to_string(sender) + ",\"set\":" + std::to_string(s) + "}";
  w_.line(buf_);
}

Json alliance_trace_meta(const behavior::TaskTable& table) {
  Json sets = Json::array();
  for (int s = 1; s <= table.set_count(); ++s) {
    const auto id = static_cast<behavior::SetId>(s);
    sets.push_back({{"id", s},
                    {"name", table.set_name(id)},
                    {"class", table.class_of(id)},
                    {"task", table.task_of(id)}});
  }
  Json classes = Json::array();
  for (int c = 0; c < table.class_count(); ++c) {
    Json ids = Json::array();
    for (const auto s : table.class_spec(c).sets) ids.push_back(s);
    classes.push_back({{"name", table.class_spec(c).name}, {"sets", ids}});
  }
  return {{"sets", sets}, {"classes", classes}};
}

void ScenarioTrace::started(const behavior::TaskTable& table) {
  Json meta = alliance_trace_meta(table);
  for (const auto& [k, v] : extra_.items()) meta[k] = v;
  w_.header(kind_, meta);
}

}  // namespace gremlins::sim
