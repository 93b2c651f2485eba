// `swarmnet link`: the link budget between two points (docs/swarmnet-link.md).
#pragma once

#include <memory>

#include "command.h"

namespace swarmnet::cli {

std::unique_ptr<Command> MakeLinkCommand();

}  // namespace swarmnet::cli
