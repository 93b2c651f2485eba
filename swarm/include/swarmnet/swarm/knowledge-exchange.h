// How Algorithm 2's knowledge (lines 5-8) and the command center's target
// updates travel between nodes. SwarmController owns one exchange and calls
// it; the exchange reaches the vehicles only through ExchangeHost. Two
// implementations:
//   IdealExchange  -- the paper's separate control channel: instantaneous and
//                     loss-free on every link the LinkBudget says decodes a
//                     control frame (ideal-exchange.h);
//   InbandExchange -- real UDP broadcasts (and unicast target updates) through
//                     the node's own stack, merged if and when they arrive
//                     (inband-exchange.h).
#pragma once

#include <cstdint>
#include <span>

#include "swarmnet/control/knowledge.h"
#include "swarmnet/control/target.h"
#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/random.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

class NetDevice;
class Node;
class Simulation;

// The two exchanges by name, for scenario files and command lines.
enum class ExchangeMode : uint8_t { kIdeal, kInband };
template <>
struct EnumNames<ExchangeMode> {
  static constexpr std::array<EnumName<ExchangeMode>, 2> kTable{
      {{ExchangeMode::kIdeal, "ideal"}, {ExchangeMode::kInband, "inband"}}};
};

// What an exchange may see and do of the controller's vehicles.
class ExchangeHost {
 public:
  virtual size_t VehicleCount() const = 0;
  virtual bool Alive(uint32_t vehicle) const = 0;
  virtual const KnowledgeBase& Knowledge(uint32_t vehicle) const = 0;
  virtual RandomStream& Rng(uint32_t vehicle) = 0;
  // `vehicle` received `items` from another node: merge by freshness, count,
  // fire knowledge_learned (and target_updated if the target changed).
  virtual void Learn(uint32_t vehicle, std::span<const KnowledgeItem> items) = 0;
  // The command center's target update `version` (issued at `issued`),
  // which names `target`, reached `vehicle`. The update's own target, not
  // the world's current one: another change may have happened since.
  virtual void LearnTarget(uint32_t vehicle, const Target& target, uint32_t version,
                           Time issued) = 0;

 protected:
  ~ExchangeHost() = default;
};

class KnowledgeExchange {
 public:
  struct Counters {
    uint64_t messages_sent = 0;      // in-band broadcasts sent
    uint64_t messages_received = 0;  // in-band messages merged
    uint64_t ideal_links = 0;        // decodable links used by the ideal exchange
    static constexpr std::array<CounterField<Counters>, 3> kFields{
        {{"messages_sent", &Counters::messages_sent},
         {"messages_received", &Counters::messages_received},
         {"ideal_links", &Counters::ideal_links}}};
  };

  virtual ~KnowledgeExchange() = default;

  // Once, by SwarmController's constructor; `slot` is the control period Δt.
  virtual void Attach(Simulation& sim, ExchangeHost& host, Time slot) = 0;
  // Vehicle `id` (ids count from 0 in the order added) lives on `node`,
  // talks through `device`.
  virtual void AddVehicle(uint32_t id, Node& node, NetDevice& device) = 0;
  virtual void SetServer(Node& node, NetDevice& device) = 0;
  // This slot's exchange among the alive vehicles. Returns how long until
  // its knowledge is in and the vehicles may decide: zero when the exchange
  // finished inside the call.
  virtual Time ShareKnowledge() = 0;
  // The server tries once to tell `vehicle` the target `target` (update
  // `version`, issued at `issued`).
  virtual void SendTargetUpdate(uint32_t vehicle, const Target& target, uint32_t version,
                                Time issued) = 0;
  // How many slots the server repeats an update to a vehicle that has not
  // learnt it (its own resend policy: an exchange that can tell delivery
  // retries until it succeeds).
  virtual int TargetUpdateRepeats() const = 0;

  const Counters& GetCounters() const { return counters_; }

 protected:
  Counters counters_;
};

}  // namespace swarmnet
