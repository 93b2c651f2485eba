#pragma once

#include <memory>

#include "command.h"

namespace swarmnet::cli {
std::unique_ptr<Command> MakeScenariosCommand();
}  // namespace swarmnet::cli
