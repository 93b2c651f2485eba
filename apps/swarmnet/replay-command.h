#pragma once

#include <memory>

#include "command.h"

namespace swarmnet::cli {
std::unique_ptr<Command> MakeReplayCommand();
}  // namespace swarmnet::cli
