// "an integer", "a table", ...: how error messages of the scenario and sweep
// file parsers name the TOML type they found.
#pragma once

#include <toml++/toml.h>

namespace swarmnet {

inline const char* TomlTypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "an unknown TOML value";
  }
}

}  // namespace swarmnet
