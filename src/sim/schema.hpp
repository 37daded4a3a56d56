#pragma once
// Typed parameter schemas: the single place where an experiment's parameters are named,
// typed, bounded, documented and defaulted. A Schema<Cfg> parses a JSON object into a
// Cfg (rejecting unknown keys with a suggestion, wrong types and out-of-range values
// through ConfigSource), emits the fully resolved Cfg back as JSON, and lists its
// parameters for `gremlins describe`. Nested objects are groups with their own schema,
// so a layer's parameters (e.g. the PHY's) are declared once and reused by every
// experiment that embeds that layer.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sim/config_error.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

struct ParamInfo {
  std::string path;        // dotted key path
  std::string type;        // integer, number, boolean, string, or a custom description
  std::string unit;        // SI unit or "1" for dimensionless counts; "" for non-quantities
  Json default_value;      // null when the parameter has no default (optional group)
  std::string constraint;  // human-readable admissible set, e.g. ">= 1"
  std::string meaning;
  // "" for a kind's own keys; otherwise the dotted path of the shared parameter group
  // (a schema marked Schema::shared(), such as the PHY's) that the key belongs to.
  std::string group;
};

// A shared parameter group as a kind embeds it: its dotted path and what it holds.
struct ParamGroup {
  std::string path;
  std::string meaning;
};

// Closed or open bounds on a real parameter.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Bounds at_least(double v) { return {v, std::numeric_limits<double>::infinity()}; }
  static Bounds above(double v) {
    return {v, std::numeric_limits<double>::infinity(), true, false};
  }
  static Bounds between(double a, double b) { return {a, b}; }
  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string describe() const;
};

std::string format_number(double v);

// `params` in the order describe lists them: the kind's own keys first, then each shared
// group's keys, groups in the order they first appear; declaration order within each.
std::vector<ParamInfo> own_keys_first(std::vector<ParamInfo> params);

// Every time parameter (unit "s") becomes a des::Time, int64 nanoseconds (+-292 years),
// and is added to the clock and to other times. kMaxTimeS (about 31.7 years) keeps any
// sum of a few such values inside int64; kTimeResolutionS is the kernel's tick, so a
// positive time never rounds to zero.
inline constexpr double kMaxTimeS = 1.0e9;
inline constexpr double kTimeResolutionS = 1.0e-9;

// `b` narrowed to what a time parameter may take: |t| <= kMaxTimeS, and a bound "> 0"
// becomes ">= kTimeResolutionS". Schema::number applies it to every parameter in "s".
Bounds time_bounds(Bounds b);

template <class Cfg>
class Schema {
 public:
  // Integer parameter in [lo, hi]. Accepts a JSON integer, or a float with an exact
  // integral value (so "--set n=1e6" works).
  template <class T>
  Schema& integer(std::string key, T Cfg::*member, T def, T lo, T hi, std::string unit,
                  std::string meaning) {
    static_assert(std::is_integral_v<T>);
    std::string constraint = range_text(static_cast<double>(lo), static_cast<double>(hi));
    std::string expected = "an integer" + (constraint.empty() ? "" : " " + constraint);
    add(
        {key, "integer", std::move(unit), Json(def), constraint, std::move(meaning), ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          if (!v) return void(c.*member = def);
          double x = 0;
          if (v->is_number_integer()) {
            x = static_cast<double>(v->get<std::int64_t>());
            if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
              src.fail(path, expected, v);
          } else if (v->is_number_float() && std::isfinite(v->get<double>()) &&
                     std::floor(v->get<double>()) == v->get<double>()) {
            x = v->get<double>();
          } else {
            src.fail(path, expected, v);
          }
          if (x < static_cast<double>(lo) || x > static_cast<double>(hi))
            src.fail(path, expected, v);
          c.*member =
              v->is_number_integer() ? static_cast<T>(v->get<std::int64_t>()) : static_cast<T>(x);
        },
        [=](const Cfg& c) { return Json(c.*member); });
    return *this;
  }

  // Real parameter (JSON integer or float) within bounds; in unit "s", within
  // time_bounds(b).
  Schema& number(std::string key, double Cfg::*member, double def, Bounds b, std::string unit,
                 std::string meaning) {
    if (unit == "s") b = time_bounds(b);
    std::string constraint = b.describe();
    std::string expected = "a number" + (constraint.empty() ? "" : " " + constraint);
    add(
        {key, "number", std::move(unit), Json(def), constraint, std::move(meaning), ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          if (!v) return void(c.*member = def);
          if (!v->is_number() || !b.contains(v->get<double>())) src.fail(path, expected, v);
          c.*member = v->get<double>();
        },
        [=](const Cfg& c) { return Json(c.*member); });
    return *this;
  }

  Schema& boolean(std::string key, bool Cfg::*member, bool def, std::string meaning) {
    add(
        {key, "boolean", "", Json(def), "true or false", std::move(meaning), ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          if (!v) return void(c.*member = def);
          if (!v->is_boolean()) src.fail(path, "true or false", v);
          c.*member = v->get<bool>();
        },
        [=](const Cfg& c) { return Json(c.*member); });
    return *this;
  }

  // String parameter restricted to a list of options.
  Schema& choice(std::string key, std::string Cfg::*member, std::string def,
                 std::vector<std::string> options, std::string meaning) {
    const std::string expected = one_of(options);
    add(
        {key, "string", "", Json(def), expected, std::move(meaning), ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          if (!v) return void(c.*member = def);
          if (!v->is_string()) src.fail(path, expected, v);
          const auto s = v->get<std::string>();
          bool ok = false;
          for (const auto& o : options) ok = ok || o == s;
          if (!ok) {
            const std::string near = nearest_key(s, options);
            src.fail(path, expected + (near.empty() ? "" : " (did you mean \"" + near + "\"?)"), v);
          }
          c.*member = s;
        },
        [=](const Cfg& c) { return Json(c.*member); });
    return *this;
  }

  // An enum parameter named by strings: the document and the emitted config carry the
  // option's name, the model gets the enum value.
  template <class E>
  requires std::is_enum_v<E> Schema& choice(std::string key, E Cfg::*member, E def,
                                            std::vector<std::pair<std::string, E>> options,
                                            std::string meaning) {
    std::vector<std::string> names;
    std::string def_name;
    for (const auto& [n, e] : options) {
      names.push_back(n);
      if (e == def) def_name = n;
    }
    const std::string expected = one_of(names);
    add(
        {key, "string", "", Json(def_name), expected, std::move(meaning), ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          if (!v) return void(c.*member = def);
          if (!v->is_string()) src.fail(path, expected, v);
          const auto s = v->get<std::string>();
          for (const auto& [n, e] : options)
            if (n == s) return void(c.*member = e);
          const std::string near = nearest_key(s, names);
          src.fail(path, expected + (near.empty() ? "" : " (did you mean \"" + near + "\"?)"), v);
        },
        [=](const Cfg& c) {
          for (const auto& [n, e] : options)
            if (e == c.*member) return Json(n);
          return Json(nullptr);
        });
    return *this;
  }

  // Any other type: `parse` turns the JSON value into a T (calling src.fail on bad input),
  // `emit` turns a T back into JSON.
  template <class T, class Parse, class Emit>
  Schema& custom(std::string key, T Cfg::*member, T def, std::string type, std::string unit,
                 std::string constraint, Parse parse, Emit emit, std::string meaning) {
    Json def_json = emit(def);
    add(
        {key, std::move(type), std::move(unit), def_json, std::move(constraint), std::move(meaning),
         ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          c.*member = v ? parse(*v, src, path) : def;
        },
        [=](const Cfg& c) { return Json(emit(c.*member)); });
    return *this;
  }

  // As custom, but an absent key takes def(cfg) from the fields declared before it (a
  // preset such as alliance.variant); `default_doc` is what describe lists as its default.
  template <class T, class Parse, class Emit>
  Schema& custom_derived(std::string key, T Cfg::*member, std::function<T(const Cfg&)> def,
                         Json default_doc, std::string type, std::string unit,
                         std::string constraint, Parse parse, Emit emit, std::string meaning) {
    add(
        {key, std::move(type), std::move(unit), std::move(default_doc), std::move(constraint),
         std::move(meaning), ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          c.*member = v ? parse(*v, src, path) : def(c);
        },
        [=](const Cfg& c) { return Json(emit(c.*member)); });
    return *this;
  }

  // A nested object parsed by its own schema; absent means all of its defaults.
  template <class Sub>
  Schema& group(std::string key, Sub Cfg::*member, Schema<Sub> sub, std::string meaning) {
    embed(key, sub, meaning, "");
    add(
        {key, "object", "", Json(), "", meaning, ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          c.*member = sub.parse(v ? *v : Json::object(), src, path);
        },
        [=](const Cfg& c) { return sub.emit(c.*member); }, /*listed=*/false);
    return *this;
  }

  // A nested object that may be absent (std::nullopt); when present, parsed by `sub`.
  template <class Sub>
  Schema& optional_group(std::string key, std::optional<Sub> Cfg::*member, Schema<Sub> sub,
                         std::string meaning) {
    embed(key, sub, meaning, " (only if '" + key + "' is given)");
    add(
        {key, "object", "", Json(), "optional", meaning, ""},
        [=](const Json* v, Cfg& c, const ConfigSource& src, const std::string& path) {
          if (v && !v->is_null()) {
            c.*member = sub.parse(*v, src, path);
          } else {
            c.*member = std::nullopt;
          }
        },
        [=](const Cfg& c) { return c.*member ? sub.emit(*(c.*member)) : Json(); });
    return *this;
  }

  // A constraint between fields, checked after every field is parsed (so `validate` and a
  // sweep's up-front check catch it). It reports through src.fail(join_path(base, key),
  // expected, &value) like a field does.
  using Check = std::function<void(const Cfg&, const ConfigSource&, const std::string& base)>;
  Schema& check(Check c) {
    checks_.push_back(std::move(c));
    return *this;
  }

  // Parses `obj` (which must be a JSON object whose keys are all known) into a Cfg.
  // `base` is the key path of `obj` within the document, for messages.
  Cfg parse(const Json& obj, const ConfigSource& src, const std::string& base = "") const {
    if (!obj.is_object()) src.fail(base.empty() ? "<top level>" : base, "an object", &obj);
    std::vector<std::string> keys;
    for (const auto& f : fields_) keys.push_back(f.info.path);
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool known = false;
      for (const auto& k : keys) known = known || k == it.key();
      if (!known) src.unknown_key(join_path(base, it.key()), it.key(), keys);
    }
    Cfg cfg{};
    for (const auto& f : fields_) {
      const auto it = obj.find(f.info.path);
      f.read(it == obj.end() ? nullptr : &*it, cfg, src, join_path(base, f.info.path));
    }
    for (const auto& c : checks_) c(cfg, src, base);
    return cfg;
  }

  // The fully resolved configuration; absent optional groups are left out.
  Json emit(const Cfg& cfg) const {
    Json out = Json::object();
    for (const auto& f : fields_) {
      Json v = f.write(cfg);
      if (!v.is_null()) out[f.info.path] = std::move(v);
    }
    return out;
  }

  // `one of "a", "b", "c"`: what a choice expects.
  static std::string one_of(const std::vector<std::string>& options) {
    std::string list;
    for (std::size_t i = 0; i < options.size(); ++i)
      list += (i ? ", \"" : "\"") + options[i] + "\"";
    return "one of " + list;
  }

  // Marks this schema as a shared parameter group: a layer's parameters (the PHY's, the
  // MAC's, the world's, ...) that several kinds embed with group(). Its keys, and those of
  // any group inside it, then carry the path it is embedded at as ParamInfo::group, so
  // that `gremlins describe` can list a kind's own keys first and each shared group under
  // a heading of its own. Parsing is unaffected.
  Schema& shared() {
    shared_ = true;
    return *this;
  }
  bool is_shared() const { return shared_; }

  // The shared groups embedded in this schema, with dotted paths, in declaration order.
  const std::vector<ParamGroup>& param_groups() const { return groups_; }

  // Every leaf parameter, nested ones with dotted paths, in declaration order.
  std::vector<ParamInfo> params() const {
    std::vector<ParamInfo> out;
    std::size_t n = 0;
    for (const auto& f : fields_) {
      if (f.listed) out.push_back(f.info);
      for (; n < nested_.size() && nested_[n].path.rfind(f.info.path + ".", 0) == 0; ++n)
        out.push_back(nested_[n]);
    }
    return out;
  }

 private:
  using Read = std::function<void(const Json*, Cfg&, const ConfigSource&, const std::string&)>;
  using Write = std::function<Json(const Cfg&)>;
  struct Field {
    ParamInfo info;
    Read read;
    Write write;
    bool listed;
  };

  static std::string range_text(double lo, double hi) { return Bounds{lo, hi}.describe(); }

  // Lists `sub`'s parameters under `key`: in the group `key` if `sub` is shared (an
  // outer shared group wins over an inner one), else keeping their own groups, prefixed.
  template <class Sub>
  void embed(const std::string& key, const Schema<Sub>& sub, const std::string& meaning,
             const std::string& note) {
    for (auto p : sub.params()) {
      p.path = join_path(key, p.path);
      p.meaning += note;
      if (sub.is_shared()) {
        p.group = key;
      } else if (!p.group.empty()) {
        p.group = join_path(key, p.group);
      }
      nested_.push_back(std::move(p));
    }
    if (sub.is_shared()) return void(groups_.push_back({key, meaning}));
    for (auto g : sub.param_groups()) groups_.push_back({join_path(key, g.path), g.meaning});
  }

  void add(ParamInfo info, Read read, Write write, bool listed = true) {
    fields_.push_back({std::move(info), std::move(read), std::move(write), listed});
  }

  std::vector<Field> fields_;
  std::vector<ParamInfo> nested_;
  std::vector<Check> checks_;
  std::vector<ParamGroup> groups_;
  bool shared_ = false;
};

}  // namespace gremlins::sim
