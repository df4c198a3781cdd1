#include "toml_value.hpp"

#include <sstream>

namespace tsswarm::app::detail {

std::string describe_node(const toml::node& n) {
  std::ostringstream s;
  switch (n.type()) {
    case toml::node_type::integer: s << "an integer (" << n.as_integer()->get() << ")"; break;
    case toml::node_type::floating_point: s << "a floating-point number (" << *n.as_floating_point() << ")"; break;
    case toml::node_type::string: s << "a string (\"" << n.as_string()->get() << "\")"; break;
    case toml::node_type::boolean: s << "a boolean (" << (n.as_boolean()->get() ? "true" : "false") << ")"; break;
    case toml::node_type::array: s << "an array"; break;
    case toml::node_type::table: s << "a table"; break;
    case toml::node_type::date: s << "a date"; break;
    case toml::node_type::time: s << "a time"; break;
    case toml::node_type::date_time: s << "a date-time"; break;
    case toml::node_type::none: s << "nothing"; break;
  }
  return s.str();
}

std::string region_origin(const toml::source_region& r) {
  std::string out = r.path ? *r.path : std::string("<input>");
  if (r.begin.line > 0) {
    out += ':';
    out += std::to_string(r.begin.line);
    out += ':';
    out += std::to_string(r.begin.column);
  }
  return out;
}

namespace {

[[noreturn]] void fail(const OriginFn& origin, const toml::node& at, const std::string& key, const std::string& msg) {
  throw ExperimentError(origin(at), key, msg);
}

std::string wrong_type(const KeySpec& spec, const toml::node& n) {
  return "expected " + std::string(kind_description(spec.kind)) + ", got " + describe_node(n);
}

hal::Colour to_colour(const toml::node& n, const std::string& key, const OriginFn& origin) {
  if (!n.is_string()) fail(origin, n, key, "expected a colour name (a string), got " + describe_node(n));
  const std::string& name = n.as_string()->get();
  hal::Colour c{};
  if (!hal::colour_from_name(name, c))
    fail(origin, n, key, "unknown colour \"" + name + "\" (known: " + colour_names() + ")");
  return c;
}

}  // namespace

void apply_node(Experiment& e, const KeySpec& spec, const toml::node& n, const OriginFn& origin) {
  const std::string key(spec.key);
  KeyValue v;
  switch (spec.kind) {
    case KeyKind::boolean:
      if (!n.is_boolean()) fail(origin, n, key, wrong_type(spec, n));
      v = n.as_boolean()->get();
      break;
    case KeyKind::integer:
      if (!n.is_integer()) fail(origin, n, key, wrong_type(spec, n));
      v = n.as_integer()->get();
      break;
    case KeyKind::seed:
      // TOML integers stop at 2^63 - 1; larger seeds (half of a batch's
      // derived seeds) are written as decimal strings.
      if (n.is_integer()) v = n.as_integer()->get();
      else if (n.is_string()) v = n.as_string()->get();
      else fail(origin, n, key, wrong_type(spec, n));
      break;
    case KeyKind::real:
      if (n.is_integer()) v = static_cast<double>(n.as_integer()->get());
      else if (n.is_floating_point()) v = n.as_floating_point()->get();
      else fail(origin, n, key, wrong_type(spec, n));
      break;
    case KeyKind::text:
      if (!n.is_string()) fail(origin, n, key, wrong_type(spec, n));
      v = n.as_string()->get();
      break;
    case KeyKind::colour:
      v = to_colour(n, key, origin);
      break;
    case KeyKind::colour_list: {
      const auto* arr = n.as_array();
      if (!arr) fail(origin, n, key, wrong_type(spec, n));
      std::vector<hal::Colour> list;
      // Forget the element origins of a list this one replaces.
      const std::string prefix = key + "[";
      for (auto it = e.origins.lower_bound(prefix); it != e.origins.end() && it->first.starts_with(prefix);)
        it = e.origins.erase(it);
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const std::string ek = key + "[" + std::to_string(i) + "]";
        list.push_back(to_colour((*arr)[i], ek, origin));
        e.origins[ek] = origin((*arr)[i]);
      }
      v = std::move(list);
      break;
    }
  }
  if (const std::string msg = set_value(e, spec, v); !msg.empty()) fail(origin, n, key, msg);
  e.origins[key] = origin(n);
}

}  // namespace tsswarm::app::detail
