// The paper's Section IV setting. What the paper fixes: 40 m x 40 m area,
// 4 vehicles, 9 obstacles among them circles of radius 3 at (6, 6), (10, 15)
// and (20, 20), target (30, 30), 6 circling threats (4 on a circle centred
// at the target, 1 centred at (28, 24), 1 at (24, 28)), R_d = 3,
// R_e = sqrt(2)/2, flows 0->3, 2->0, 1->2; Fig. 3 grows (10, 15) to radius 5
// and adds (10, 20) radius 4; Fig. 5 starts with the target at (20, 30) and
// moves it to (30, 30) at snapshot 20, telling vehicle 1.
//
// What it does not give, chosen here and kept fixed (docs/REPRODUCTION.md):
// the other six obstacles; the start positions (vehicles 1 and 2 start side
// by side, so flow 3 has no obstacle between its ends; vehicles 0 and 3
// start on either side of the (6, 6) / (10, 15) / (20, 20) diagonal, so
// flows 1 and 2 cross it); the orbits (radius 5 around the target at
// 0.05-0.1 rad/s, radius 2 around the other two centres at 0.1-0.2 rad/s, a
// new random speed every 5 s); the target disc (radius 3: four vehicles that
// keep d0 = 1.5 m apart fit inside, a point could never be "reached" by
// all); the radio (802.11b at 2 Mbit/s, ns-2's default rate, 16 dBm,
// log-distance n = 3, Fresnel obstruction); flows of 512 B at 400 kbit/s.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "swarmnet/experiment/swarm-scenario.h"

namespace swarmnet {

SwarmScenario PaperScenario(int figure) {
  if (figure < 2 || figure > 5) {
    throw std::invalid_argument("PaperScenario: figure must be 2, 3, 4 or 5, got " +
                                std::to_string(figure));
  }
  SwarmScenario s;
  s.name = "fig" + std::to_string(figure);
  s.area = Rect{{0, 0}, {40, 40}};
  s.obstacles = {
      {{6, 6}, 3, {}},  {{10, 15}, 3, {}},  {{20, 20}, 3, {}},  // the paper's three
      {{30, 8}, 2, {}}, {{16, 33}, 2, {}},  {{35, 17}, 1.5, {}},
      {{4, 30}, 2, {}}, {{24, 6}, 1.5, {}}, {{14, 25}, 1.5, {}},
  };
  if (figure >= 3) {
    s.obstacles[1].radius = 5;
    s.obstacles.push_back({{10, 20}, 4, {}});
  }
  const double pi = std::numbers::pi;
  for (int k = 0; k < 4; ++k) {
    s.threats.push_back({{30, 30}, 5, 0.07, k * pi / 2, 0.05, 0.1, 5});
  }
  s.threats.push_back({{28, 24}, 2, -0.15, 0, -0.2, -0.1, 5});
  s.threats.push_back({{24, 28}, 2, 0.15, pi, 0.1, 0.2, 5});
  s.target = {{30, 30}, 3};
  if (figure == 5) {
    s.target = {{20, 30}, 3};
    s.target_changes.push_back({20, {{30, 30}, 3}, {1}});
  }
  s.vehicles = {{2, 18}, {3, 2}, {5, 3}, {16, 2}};
  s.server = {2, 2};
  s.algorithm = figure >= 4 ? 2 : 1;
  s.exchange = ExchangeMode::kIdeal;
  s.step.max_speed = 1.0;
  s.step.slot = Seconds(1);
  s.escape.enabled = true;
  // Influence ranges beyond R_d, so that what a vehicle learns from others
  // (Algorithm 2) can change its path: with every term cut off inside R_d,
  // knowledge beyond the sensing range would never enter the gradient.
  s.terms.threat.rho0 = 4;
  s.weights.threat = 3;
  s.terms.neighbour.d1 = 6;
  // 802.11b at 2 Mbit/s, ns-2's default data rate (the paper's simulator):
  // at 11 Mbit/s the link margin hides most of the shadowing.
  s.data_rate_mbps = 2;
  s.flows = {{1, 0, 3, 512, 400e3, 0.5, -1},
             {2, 2, 0, 512, 400e3, 0.5, -1},
             {3, 1, 2, 512, 400e3, 0.5, -1}};
  s.snapshot = 1;
  s.duration = figure == 5 ? 100 : 80;  // Fig. 5's detour takes longer
  return s;
}

}  // namespace swarmnet
