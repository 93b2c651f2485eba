// The one way wifi's config structs reject a bad field (not installed):
//
//   const ConfigCheck require("DcfMacConfig");
//   require(queue_limit >= 1, "queue_limit must be >= 1 packet");
//
// throws std::invalid_argument("DcfMacConfig: queue_limit must be >= 1 packet").
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace swarmnet {

class ConfigCheck {
 public:
  explicit ConfigCheck(std::string_view config) : config_(config) {}
  void operator()(bool ok, std::string_view what) const {
    if (!ok) throw std::invalid_argument(std::string(config_) + ": " + std::string(what));
  }

 private:
  std::string_view config_;
};

}  // namespace swarmnet
