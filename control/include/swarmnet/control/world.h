// The ground truth the vehicles steer in (paper, Secs. II and IV): the area A,
// its static obstacles (the same ObstacleSet the radio's obstruction loss
// uses), the moving threats, the target T, and which vehicles are alive.
//
// The world answers the questions of Algorithms 1 and 2: what does a vehicle
// at p sense within R_d (line 5), which vehicles are destroyed because a
// threat came within R_e (line 10/12), is a vehicle inside the target (line 3).
// Threat and vehicle positions are functions of simulated time, so any
// mobility model (MobilityModel::Position) can be plugged in without this
// module depending on mobility/.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "swarmnet/control/target.h"
#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/rect.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

using PositionFunction = std::function<Vec2(Time)>;

struct WorldConfig {
  Rect area{{0, 0}, {40, 40}};              // A: the paper's 40 m x 40 m (Sec. IV)
  double detection_range = 3.0;             // R_d [m] (Sec. IV)
  double kill_radius = std::sqrt(2.0) / 2;  // R_e [m] (Sec. IV)
};

struct SensedVehicle {
  uint32_t id;
  Vec2 position;
};
struct SensedThreat {
  uint32_t id;
  Vec2 position;
};

// One local detection (Algorithm 1 line 5): everything within R_d.
struct SensedSet {
  Time when;
  std::vector<SensedVehicle> vehicles;  // alive, excluding the sensing vehicle
  std::vector<int> obstacles;           // ObstacleSet ids with Distance <= R_d
  std::vector<SensedThreat> threats;
};

class World {
 public:
  // Throws std::invalid_argument for an empty area or one of zero width or
  // height, a non-positive or non-finite R_d or R_e, or R_e >= R_d (a threat
  // could kill before it can be seen).
  explicit World(WorldConfig config = {});

  const WorldConfig& Config() const { return config_; }
  const Rect& Area() const { return config_.area; }

  // Obstacles: ids are ObstacleSet ids. Throws std::invalid_argument when the
  // obstacle contains a vehicle's position at time `now` or the target centre.
  int AddObstacle(Obstacle obstacle, Time now = Time{});
  const ObstacleSet& Obstacles() const { return obstacles_; }

  // Returns the threat id (0, 1, ...). Throws std::invalid_argument for an
  // empty function.
  uint32_t AddThreat(PositionFunction position);
  int ThreatCount() const { return static_cast<int>(threats_.size()); }
  Vec2 ThreatPosition(uint32_t id, Time now) const;

  // Returns the vehicle id (0, 1, ...). Throws std::invalid_argument for an
  // empty function, or a position at `now` outside the area or inside (or on)
  // an obstacle.
  uint32_t AddVehicle(PositionFunction position, Time now = Time{});
  int VehicleCount() const { return static_cast<int>(vehicles_.size()); }
  bool Alive(uint32_t id) const { return vehicles_.at(id).alive; }
  Vec2 VehiclePosition(uint32_t id, Time now) const { return vehicles_.at(id).position(now); }
  std::vector<uint32_t> AliveVehicles() const;

  // The target, changeable at run time (the server's update, Sec. II). Each
  // SetTarget increments the version (the first target has version 1; 0 means
  // "none set"). Throws std::invalid_argument for a centre outside the area
  // or a negative or non-finite radius.
  void SetTarget(Target target);
  const Target& GetTarget() const { return target_; }
  uint32_t TargetVersion() const { return target_version_; }
  bool InsideTarget(Vec2 p) const { return target_version_ > 0 && target_.Contains(p); }

  // Everything within `range` of p at `now`: alive vehicles other than
  // `self` (pass kNoVehicle to include all) with |q - p| <= range, obstacles
  // with Distance(p) <= range, threats with |m - p| <= range.
  static constexpr uint32_t kNoVehicle = UINT32_MAX;
  SensedSet Sense(Vec2 p, double range, Time now, uint32_t self = kNoVehicle) const;
  // The same for vehicle `id` at its own position with R_d.
  SensedSet Sense(uint32_t id, Time now) const;

  // Algorithm 1 line 10: marks every alive vehicle closer than R_e to a
  // threat as destroyed (distance < R_e: keeping exactly R_e is allowed, as
  // "keep at least a distance of R_e", Sec. II) and returns their ids.
  std::vector<uint32_t> KillCheck(Time now);
  // Algorithm 1 line 3: some alive vehicle is outside the target.
  bool MissionRunning(Time now) const;

 private:
  struct Vehicle {
    PositionFunction position;
    bool alive = true;
  };
  WorldConfig config_;
  ObstacleSet obstacles_;
  std::vector<PositionFunction> threats_;
  std::vector<Vehicle> vehicles_;
  Target target_;
  uint32_t target_version_ = 0;
};

}  // namespace swarmnet
