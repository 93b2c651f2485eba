// A fixture for tests/architecture: routing including a wifi header must be
// reported by layering.cmake (the ctest expects that run to fail).
#include "swarmnet/wifi/device/wifi-net-device.h"
