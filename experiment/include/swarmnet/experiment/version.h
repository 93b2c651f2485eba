// The swarmnet release this library is (CMake's PROJECT_VERSION), as stored in
// every results database row and printed by `swarmnet --version`.
#pragma once

namespace swarmnet {

const char* SwarmnetVersion();

}  // namespace swarmnet
