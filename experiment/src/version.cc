#include "swarmnet/experiment/version.h"

namespace swarmnet {

const char* SwarmnetVersion() { return SWARMNET_VERSION; }

}  // namespace swarmnet
