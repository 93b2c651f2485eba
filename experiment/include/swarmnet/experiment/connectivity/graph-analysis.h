// The link-graph analysis (AnalyseGraph, AlgebraicConnectivity) lives in
// control/ (swarmnet/control/graph-analysis.h) since issue #15's
// articulation-point request criterion: the vehicles' relay requests
// (swarm/) analyse their known neighbourhood with it, and swarm/ may not
// include experiment/. This header keeps experiment's include path working.
#pragma once

#include "swarmnet/control/graph-analysis.h"
