#pragma once

#include <memory>

#include "command.h"

namespace swarmnet::cli {

std::unique_ptr<Command> MakeMergeCommand();

}  // namespace swarmnet::cli
