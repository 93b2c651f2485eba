// RunSwarmScenario: a SwarmScenario made into one simulation, in the order
// an ns-3 script would build it: world, nodes and their mobility, wifi
// (channel with the world's obstacles), internet stack + DSR, controller,
// flows, traces; run; collect.
#include "swarmnet/experiment/swarm-simulation.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "swarmnet/control/knowledge.h"
#include "swarmnet/control/relay-planner.h"
#include "swarmnet/control/world.h"
#include "swarmnet/core/fault/fault-injector.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/experiment/connectivity/connectivity-monitor.h"
#include "swarmnet/mobility/circular-orbit-mobility.h"
#include "swarmnet/mobility/mobility-helper.h"
#include "swarmnet/routing/apps/flow-helper.h"
#include "swarmnet/routing/helper/dsr-helper.h"
#include "swarmnet/routing/helper/internet-stack-helper.h"
#include "swarmnet/routing/stats/flow-monitor.h"
#include "swarmnet/swarm/controller-helper.h"
#include "swarmnet/swarm/ideal-exchange.h"
#include "swarmnet/swarm/inband-exchange.h"
#include "swarmnet/swarm/relay-service.h"
#include "swarmnet/swarm/swarm-controller.h"
#include "swarmnet/wifi/channel/wifi-link-budget.h"
#include "swarmnet/wifi/helper/wifi-helper.h"
#include "swarmnet/wifi/phy/noise.h"
#include "swarmnet/wifi/propagation/propagation-link-predictor.h"
#include "swarmnet/wifi/trace/pcap-tap.h"

namespace swarmnet {

namespace {

std::unique_ptr<RelayPlanner> MakePlanner(RelayPlannerKind kind) {
  switch (kind) {
    case RelayPlannerKind::kAnnealing:
      return std::make_unique<AnnealingPlanner>();
    case RelayPlannerKind::kChainCover:
      return std::make_unique<ChainCoverPlanner>();
  }
  throw std::invalid_argument("unknown relays.planner");
}

// One node_stats row per counter, named by the counters' own field table.
template <DescribedCounters C>
void AddStats(SwarmResult& r, uint32_t node, const char* layer, const C& c) {
  ForEachCounter(c, [&](std::string_view name, uint64_t v) {
    r.node_stats.push_back({node, layer, std::string(name), static_cast<double>(v)});
  });
}

// The row of knowledge_snapshots for vehicle `node` at snapshot `k`.
SwarmResult::KnowledgeSnapshot KnowledgeSnapshotOf(const KnowledgeBase& kb, uint32_t node,
                                                   uint32_t k, Time now) {
  int known = 0, aged = 0;
  double max_age = 0, sum_age = 0;
  for (const KnowledgeItem& item : kb.Items()) {
    if (item.kind == KnowledgeKind::kVehicle && item.subject == node) continue;
    ++known;
    if (item.kind == KnowledgeKind::kVehicle || item.kind == KnowledgeKind::kThreat) {
      const double age = (now - item.observed).Seconds();
      max_age = std::max(max_age, age);
      sum_age += age;
      ++aged;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {node, k, known, aged ? max_age : nan, aged ? sum_age / aged : nan};
}

}  // namespace

struct SwarmSimulation::State {
  SwarmScenario sc;
  std::chrono::steady_clock::time_point wall0;
  SwarmResult result;
  std::unique_ptr<WifiLinkBudget> link_budget;               // the ideal exchange's; outlives sim
  std::unique_ptr<PropagationLinkPredictor> link_predictor;  // the link term's; outlives sim
  std::unique_ptr<WifiLinkBudget> connectivity_budget;
  std::unique_ptr<ConnectivityMonitor> connectivity;
  Simulation sim;
  World world;
  std::vector<std::unique_ptr<CircularOrbitMobility>> threats;
  uint32_t n = 0;
  NodeContainer all;
  std::vector<ControlledMobility*> mobility;
  std::vector<WifiNetDevice*> devices;
  SwarmController* ctl = nullptr;
  RelayService* relays = nullptr;
  std::vector<ControlledMobility*> relay_mobility;
  std::vector<Time> relay_airtime, relay_tx_since;
  FlowMonitor* monitor = nullptr;
  FaultInjector* faults = nullptr;
  WirelessChannel* air = nullptr;
  SwarmProgress progress;
  bool ran = false;

  explicit State(const SwarmScenario& s)
      : sc((s.Validate(), s)),
        wall0(std::chrono::steady_clock::now()),
        sim({.seed = s.seed, .run = s.run}),
        world(WorldConfig{s.area, s.detection_range, s.kill_radius}) {}
};

SwarmSimulation::~SwarmSimulation() = default;
Simulation& SwarmSimulation::Sim() { return state_->sim; }
SwarmController& SwarmSimulation::Controller() { return *state_->ctl; }
ConnectivityMonitor* SwarmSimulation::Connectivity() { return state_->connectivity.get(); }
RelayService* SwarmSimulation::Relays() { return state_->relays; }
WirelessChannel& SwarmSimulation::Channel() { return *state_->air; }

SwarmResult RunSwarmScenario(const SwarmScenario& sc, const SwarmProgress& progress) {
  return SwarmSimulation(sc).Run(progress);
}

SwarmSimulation::SwarmSimulation(const SwarmScenario& scenario)
    : state_(std::make_unique<State>(scenario)) {
  State& st = *state_;
  const SwarmScenario& sc = st.sc;
  Simulation& sim = st.sim;
  World& world = st.world;
  SwarmResult& result = st.result;
  // --- world: the same geometry the radio uses ---
  for (const ObstacleSpec& o : sc.obstacles) {
    world.AddObstacle(o.vertices.empty() ? Obstacle::Circle(o.center, o.radius)
                                         : Obstacle::Polygon(o.vertices));
  }
  world.SetTarget(Target::Disc(sc.target.center, sc.target.radius));
  auto& threats = st.threats;
  for (size_t i = 0; i < sc.threats.size(); ++i) {
    const ThreatSpec& t = sc.threats[i];
    Orbit orbit{t.center, t.radius, t.omega, t.phase, Time()};
    if (t.speed_change_interval > 0) {
      threats.push_back(std::make_unique<CircularOrbitMobility>(
          sim, sim.Stream("threat", i), orbit,
          OrbitSpeedChanges{t.omega_min, t.omega_max, Seconds(t.speed_change_interval), false}));
    } else {
      threats.push_back(std::make_unique<CircularOrbitMobility>(orbit));
    }
    world.AddThreat([m = threats.back().get()](Time now) { return m->Position(now); });
  }

  // --- nodes: vehicles 0..n-1, then the server, then the AVs ---
  const auto n = st.n = static_cast<uint32_t>(sc.vehicles.size());
  const uint32_t avs = sc.relays.mode == RelayMode::kNone ? 0 : sc.relays.count;
  st.all = NodeContainer::Create(sim, n + 1 + avs);
  NodeContainer& all = st.all;
  auto& mobility = st.mobility;
  for (uint32_t i = 0; i < n; ++i) {
    mobility.push_back(&InstallMobility(
        all[i], std::make_unique<ControlledMobility>(
                    sim, ControlledMobilityOptions{sc.vehicles[i], sc.step.max_speed, sc.area})));
  }
  all[n].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(sc.server));
  for (uint32_t k = 0; k < avs; ++k) {
    st.relay_mobility.push_back(&InstallMobility(
        all[n + 1 + k],
        std::make_unique<ControlledMobility>(
            sim, ControlledMobilityOptions{sc.server, sc.relays.max_speed, sc.area})));
  }

  // --- radio, network ---
  WifiChannelHelper channel;
  channel.law = PathLossLaw::kLogDistance;
  channel.log_distance_exponent = sc.log_distance_exponent;
  channel.log_distance_reference_loss_db = sc.reference_loss_db;
  channel.shadowing_sigma_db = sc.shadowing_sigma_db;
  channel.obstacles = sc.obstruction ? &world.Obstacles() : nullptr;
  channel.channel.obstruction_reuse_m = sc.obstruction_reuse_m;
  channel.channel.delivery_floor_dbm = sc.delivery_floor_dbm;
  WifiHelper wifi;
  wifi.standard = sc.standard;
  wifi.rate_mbps = sc.data_rate_mbps;
  wifi.phy.tx_power_dbm = sc.tx_power_dbm;
  wifi.phy.interference = sc.interference;
  wifi.phy.capture = sc.capture;
  wifi.phy.capture_margin_db = sc.capture_margin_db;
  wifi.mac.rts_threshold = sc.rts_cts ? 0 : 65535;
  // Broadcasts (Route Requests, the in-band knowledge) at the control rate,
  // as ns-2's basicRate_ and ns-3's NonUnicastMode send them.
  wifi.mac.group_rate_mbps = sc.control_rate_mbps;
  WirelessChannel& air = channel.Create(sim);
  st.air = &air;
  st.devices = wifi.Install(air, all);
  const auto& devices = st.devices;
  InternetStackHelper internet;
  // 10.0.0.0/24 up to 253 nodes (the paper's scenarios); a larger swarm gets
  // the shortest prefix its nodes, network and broadcast addresses fit in.
  while ((uint64_t{1} << (32 - internet.prefix_len)) < uint64_t{all.Size()} + 2) {
    --internet.prefix_len;
  }
  internet.Install(all);
  DsrHelper dsr;
  dsr.config = sc.dsr;
  dsr.Install(all);
  if (!sc.pcap_dir.empty()) EnablePcap(sim, devices, sc.pcap_dir);
  // AVs fly: 3D distance, no obstruction loss (docs/models/aerial-relays.md).
  st.relay_airtime.assign(avs, Time());
  st.relay_tx_since.assign(avs, Time());
  for (uint32_t k = 0; k < avs; ++k) {
    WifiPhy& phy = devices[n + 1 + k]->Phy();
    air.SetAltitude(phy, sc.relays.altitude);
    phy.state_change.Connect([&st, &sim, k](WifiPhyState from, WifiPhyState to) {
      if (to == WifiPhyState::kTx) st.relay_tx_since[k] = sim.Now();
      if (from == WifiPhyState::kTx) st.relay_airtime[k] += sim.Now() - st.relay_tx_since[k];
    });
  }

  // --- controller ---
  const WifiMode* control_mode = FindMode(wifi.standard, sc.control_rate_mbps);
  if (control_mode == nullptr) {
    throw std::invalid_argument("radio.control_rate_mbps: must be one of " +
                                AllowedRatesText(wifi.standard));
  }
  std::unique_ptr<KnowledgeExchange> exchange;
  if (sc.exchange == ExchangeMode::kIdeal) {
    st.link_budget = std::make_unique<WifiLinkBudget>(*control_mode);
    exchange = std::make_unique<IdealExchange>(
        IdealExchangeConfig{st.link_budget.get(), sc.ideal_hops_per_slot, sc.ideal_min_success});
  } else {
    exchange = std::make_unique<InbandExchange>(
        InbandExchangeConfig{sc.control_port, Seconds(sc.inband_window)});
  }
  SwarmControllerConfig cc;
  cc.algorithm = sc.algorithm;
  cc.weights = sc.weights;
  cc.terms = sc.terms;
  cc.terms.kill_radius = sc.kill_radius;
  cc.step = sc.step;
  cc.step.slot = Seconds(sc.snapshot);
  cc.escape = sc.escape;
  cc.knowledge = {Seconds(sc.knowledge_max_age), Seconds(sc.knowledge_max_age)};
  cc.stop_when_done = sc.stop_when_done;
  cc.kill_check_interval = Seconds(sc.kill_check_interval);
  cc.time_limit = Seconds(sc.duration);
  SwarmController& ctl =
      *(st.ctl = &sim.Make<SwarmController>(sim, world, cc, std::move(exchange)));
  NodeContainer vehicles;
  for (uint32_t i = 0; i < n; ++i) vehicles.Add(all[i]);
  ControllerHelper{}.Install(ctl, vehicles);
  ctl.SetServer(all[n], *devices[n]);
  // The relay criteria that judge predicted links (articulation, snr_margin)
  // use the same predictor as the communication-aware terms.
  const bool relay_predicts = sc.relays.mode == RelayMode::kEvent &&
                              (sc.relays.criteria.Has(RelayCriterion::kArticulation) ||
                               sc.relays.criteria.Has(RelayCriterion::kSnrMargin));
  if (sc.weights.link > 0 || sc.weights.connectivity > 0 || relay_predicts) {
    // The communication-aware terms predict with the channel's own distance
    // law and obstruction model, the PHY's frequency and its noise over the
    // control rate's bandwidth (no shadowing draw: a vehicle cannot know it).
    LinkPredictorConfig lp;
    lp.chain.law = PathLossLaw::kLogDistance;
    lp.chain.log_distance_exponent = sc.log_distance_exponent;
    lp.chain.log_distance_reference_loss_db = sc.reference_loss_db;
    lp.use_obstacles = sc.obstruction;
    lp.tx_power_dbm = sc.tx_power_dbm;
    lp.frequency_hz = devices[0]->Phy().FrequencyHz();
    lp.noise_floor_dbm = WToDbm(devices[0]->Phy().NoiseW(*control_mode));
    st.link_predictor = std::make_unique<PropagationLinkPredictor>(lp);
  }
  if (sc.weights.link > 0 || sc.weights.connectivity > 0) {
    ctl.SetLinkPredictor(st.link_predictor.get(), sc.link_pairs == "neighbours");
    std::vector<std::vector<uint32_t>> partners(n);
    if (sc.link_pairs == "list") {
      for (const auto& [a, b] : sc.link_pairs.list) {
        partners[a].push_back(b);
        partners[b].push_back(a);
      }
    } else {
      for (const FlowSpec& f : sc.flows) {
        partners[f.src].push_back(f.dst);
        partners[f.dst].push_back(f.src);
      }
    }
    for (uint32_t i = 0; i < n; ++i) ctl.SetLinkPartners(i, std::move(partners[i]));
  }
  for (const TargetChangeSpec& c : sc.target_changes) {
    ctl.ScheduleTargetChange(Seconds(c.time), Target::Disc(c.target.center, c.target.radius),
                             c.notify);
  }

  // --- aerial relays and the command center ---
  if (avs > 0) {
    RelayServiceConfig rc;
    rc.mode = sc.relays.mode;
    rc.plan = {sc.relays.r1, sc.relays.r2, avs, sc.relays.r_ground};
    rc.max_speed = sc.relays.max_speed;
    rc.port = sc.relays.port;
    rc.slot = Seconds(sc.snapshot);
    rc.loss_threshold = sc.relays.loss_threshold;
    rc.discovery_threshold = sc.relays.discovery_threshold;
    rc.criteria = sc.relays.criteria;
    rc.link_snr_db = sc.relays.link_snr_db;
    rc.snr_margin_db = sc.relays.snr_margin_db;
    rc.retry_timeout = Seconds(sc.relays.retry_timeout);
    rc.max_retries = sc.relays.max_retries;
    rc.renew_interval = Seconds(sc.relays.renew_interval);
    rc.hold_time = Seconds(sc.relays.hold_time);
    RelayService& rs =
        *(st.relays = &sim.Make<RelayService>(sim, ctl, rc, MakePlanner(sc.relays.planner)));
    for (uint32_t i = 0; i < n; ++i) rs.AddVehicle(i, all[i], *mobility[i], *devices[i]);
    rs.SetCenter(all[n], sc.server);
    rs.SetLinkPredictor(st.link_predictor.get());
    for (const FlowSpec& f : sc.flows) rs.AddFlow(f.src, f.dst);
    for (uint32_t k = 0; k < avs; ++k) {
      rs.AddRelay(all[n + 1 + k], *st.relay_mobility[k], *devices[n + 1 + k]);
    }
  }

  // --- traces: trajectories per snapshot (vehicles, then AVs), vehicle events ---
  ctl.slot_begin.Connect([&st, &result, &ctl, &mobility, n](uint32_t k, Time t) {
    for (uint32_t i = 0; i < n; ++i) {
      const Vec2 p = mobility[i]->Position(t);
      result.trajectories.push_back({i, k, t.Seconds(), p.x, p.y, ctl.Alive(i)});
      result.knowledge_snapshots.push_back(KnowledgeSnapshotOf(ctl.Knowledge(i), i, k, t));
    }
    for (size_t j = 0; j < st.threats.size(); ++j) {
      const Vec2 p = st.threats[j]->Position(t);
      result.threat_snapshots.push_back({static_cast<uint32_t>(j), k, t.Seconds(), p.x, p.y});
    }
    for (size_t a = 0; a < st.relay_mobility.size(); ++a) {
      const Vec2 p = st.relay_mobility[a]->Position(t);
      result.trajectories.push_back(
          {n + 1 + static_cast<uint32_t>(a), k, t.Seconds(), p.x, p.y, true});
    }
    if (st.progress) st.progress(k, t.Seconds());
  });
  ctl.destroyed.Connect([&result, &sim](uint32_t v) {
    result.vehicle_events.push_back({v, sim.Now().Seconds(), "destroyed"});
  });
  ctl.target_reached.Connect([&result, &sim](uint32_t v) {
    result.vehicle_events.push_back({v, sim.Now().Seconds(), "reached_target"});
  });
  ctl.target_updated.Connect([&result, &sim](uint32_t v, uint32_t) {
    result.vehicle_events.push_back({v, sim.Now().Seconds(), "target_updated"});
  });

  // --- connectivity: the link graph and the routes in use, read at each
  // slot start (after the trajectory point); reads state only ---
  if (sc.connectivity.enabled) {
    st.connectivity_budget = std::make_unique<WifiLinkBudget>(*control_mode);
    ConnectivityMonitorConfig mc;
    mc.link_threshold = sc.connectivity.link_threshold;
    mc.frame_bytes = sc.connectivity.frame_bytes;
    mc.record_links = sc.connectivity.record_links;
    mc.max_eigen_nodes = sc.connectivity.max_eigen_nodes;
    st.connectivity = std::make_unique<ConnectivityMonitor>(sim, *st.connectivity_budget, mc);
    ConnectivityMonitor& mon = *st.connectivity;
    for (uint32_t i = 0; i < n; ++i) mon.Add(i, *devices[i], *mobility[i]);
    mon.Add(n, *devices[n], all[n].Get<MobilityModel>());
    // AVs are vertices while they fly: a parked AV's radio is off, it neither
    // relays nor hears (docs/models/connectivity.md). Without relays there
    // are none, and the graph is the vehicles' and the center's as before.
    for (uint32_t k = 0; k < avs; ++k) {
      mon.Add(n + 1 + k, *devices[n + 1 + k], *st.relay_mobility[k]);
    }
    mon.SetActive([&ctl, &st, n](uint32_t node) {
      if (node > n) return st.devices[node]->IsLinkUp();
      return node == n || ctl.Alive(node);
    });
    std::unordered_map<uint32_t, uint32_t> node_of_address;
    const InternetStackHelper stack = internet;  // its prefix: the one Install used
    // Vehicles, the center and the AVs: a route through an AV names it.
    for (uint32_t i = 0; i < static_cast<uint32_t>(all.Size()); ++i) {
      node_of_address[stack.AddressOf(i).ToUint32()] = i;
    }
    ctl.slot_begin.Connect([&st, &result, &mon, node_of_address, stack](uint32_t k, Time t) {
      const ConnectivitySnapshot snap = mon.Measure(k);
      const GraphMetrics& m = snap.metrics;
      const int ki = static_cast<int>(k);
      result.connectivity.push_back({ki, snap.t_s, static_cast<int>(m.nodes),
                                     static_cast<int>(m.links), static_cast<int>(m.components),
                                     static_cast<int>(m.largest_component), m.lambda2,
                                     m.lambda2_weighted, static_cast<int>(m.bridges.size()),
                                     static_cast<int>(m.articulation_points.size())});
      for (const LinkRow& l : snap.links) {
        result.link_snapshots.push_back({ki, static_cast<int>(l.a), static_cast<int>(l.b),
                                         l.success_ab, l.success_ba, l.snr_ab_db, l.snr_ba_db,
                                         l.path_loss_db, l.obstruction_db, l.linked, l.bridge});
      }
      for (uint32_t v : snap.articulation_nodes) {
        result.articulation_points.push_back({ki, static_cast<int>(v)});
      }
      // The route each flow's source would use now: its cache's best
      // unexpired route to the destination (Peek: not counted as a use).
      for (const FlowSpec& f : st.sc.flows) {
        const DsrRouting& source = DsrHelper::Get(st.all[f.src]);
        const std::optional<DsrRoute> route = source.Cache().Peek(stack.AddressOf(f.dst), t);
        results::RouteSnapshotRow row{static_cast<int>(f.id), ki, -1, ""};
        if (route) {
          row.hops = static_cast<int>(route->size()) - 1;
          for (size_t h = 0; h < route->size(); ++h) {
            const auto it = node_of_address.find((*route)[h].ToUint32());
            row.path += (h ? " " : "") + (it == node_of_address.end() ? std::string("?")
                                                                      : std::to_string(it->second));
          }
        }
        result.route_snapshots.push_back(std::move(row));
      }
    });
  }

  // --- traffic ---
  FlowMonitor& monitor =
      *(st.monitor = &sim.Make<FlowMonitor>(sim, FlowMonitorConfig{Seconds(sc.snapshot)}));
  FlowHelper flows;
  flows.monitor = &monitor;
  for (const FlowSpec& f : sc.flows) {
    // Each source starts at a random offset within one packet interval: the
    // three flows' first Route Requests would otherwise leave in the same
    // nanosecond, collide, and retry in lock step (originated requests get
    // no jitter, RFC 4728 §8.2.1).
    const double interval = f.payload_bytes * 8.0 / f.rate_bps;
    const double start = f.start + sim.Stream("flow-start", f.id).Uniform(0, interval);
    flows.AddCbrFlow(all[f.src], all[f.dst], static_cast<uint16_t>(9000 + f.id), f.payload_bytes,
                     f.rate_bps, Seconds(start), Seconds(f.stop < 0 ? sc.duration : f.stop), f.id);
  }

  // --- fault injection: only built when the scenario has [[faults]], so a
  // run without any draws and schedules exactly what it did before ---
  if (!sc.faults.empty()) {
    FaultInjector& faults = *(st.faults = &sim.Make<FaultInjector>(sim));
    for (const FaultSpec& f : sc.faults) faults.Add(f.ToRule());
    air.SetFaultInjector(&faults);
    // A vehicle destroyed while its node was down stays down.
    faults.SetRecoveryGuard([&ctl, n](uint32_t node) { return node >= n || ctl.Alive(node); });
  }

  ctl.Start();
  if (st.relays != nullptr) st.relays->Start();
}

SwarmResult SwarmSimulation::Run(const SwarmProgress& progress) {
  State& st = *state_;
  if (st.ran) throw std::logic_error("SwarmSimulation::Run: already run");
  st.ran = true;
  st.progress = progress;
  const SwarmScenario& sc = st.sc;
  Simulation& sim = st.sim;
  SwarmResult& result = st.result;
  SwarmController& ctl = *st.ctl;
  FlowMonitor& monitor = *st.monitor;
  const uint32_t n = st.n;
  sim.RunUntil(Seconds(sc.duration));
  const Time end = sim.Now();

  // --- collect ---
  for (const FlowSpec& f : sc.flows) {
    const FlowStats& s = monitor.Flow(f.id);
    result.flows.push_back(
        {f.id, f.src, f.dst, s.tx_packets, s.rx_packets, s.rx_bytes, s.MeanDelay().Seconds()});
    const std::vector<double> series = monitor.ThroughputSeries(f.id, end);
    for (size_t k = 0; k < series.size(); ++k) {
      const double t0 = static_cast<double>(k) * sc.snapshot;
      const double t1 = std::min(t0 + sc.snapshot, end.Seconds());
      const uint64_t bytes = k < s.rx_bytes_per_snapshot.size() ? s.rx_bytes_per_snapshot[k] : 0;
      result.flow_snapshots.push_back({f.id, static_cast<uint32_t>(k), t0, t1, bytes, series[k]});
    }
  }
  for (uint32_t i = 0; i < st.all.Size(); ++i) {
    AddStats(result, i, "phy", st.devices[i]->Phy().GetCounters());
    AddStats(result, i, "mac", st.devices[i]->Mac().GetCounters());
    AddStats(result, i, "dsr", DsrHelper::Get(st.all[i]).GetCounters());
  }
  // The controller's counters (whole swarm) sit on the server node's row.
  AddStats(result, n, "control", ctl.GetCounters());
  AddStats(result, n, "control", ctl.Exchange().GetCounters());
  // The channel's counters (transmissions, receivers reached, cache use)
  // likewise: the channel is shared by all nodes.
  AddStats(result, n, "channel", st.air->GetCounters());
  if (st.relays != nullptr) {
    const RelayService& rs = *st.relays;
    AddStats(result, n, "relay", rs.GetCounters());
    result.relay_events = rs.Events();
    for (size_t k = 0; k < rs.RelayCount(); ++k) {
      const uint32_t node = rs.RelayNode(k);
      Time airtime = st.relay_airtime[k];
      if (st.devices[node]->Phy().State() == WifiPhyState::kTx)
        airtime += end - st.relay_tx_since[k];
      result.relay_nodes.push_back({node, sc.relays.altitude, rs.FlightDistanceM(k),
                                    airtime.Seconds(), st.devices[node]->Phy().GetCounters().tx});
    }
  }
  for (size_t i = 0; i < sc.obstacles.size(); ++i) {
    const ObstacleSpec& o = sc.obstacles[i];
    std::string wkt;
    if (!o.vertices.empty()) {
      wkt = "POLYGON((";
      for (size_t k = 0; k <= o.vertices.size(); ++k) {
        const Vec2 v = o.vertices[k % o.vertices.size()];
        wkt += (k ? ", " : "") + std::to_string(v.x) + " " + std::to_string(v.y);
      }
      wkt += "))";
    }
    result.world.push_back(
        {"obstacle", static_cast<int>(i), o.center.x, o.center.y, o.radius, wkt});
  }
  for (size_t i = 0; i < sc.threats.size(); ++i) {
    const ThreatSpec& t = sc.threats[i];
    result.world.push_back(
        {"threat_orbit", static_cast<int>(i), t.center.x, t.center.y, t.radius, ""});
  }
  if (sc.target_changes.empty()) {
    result.world.push_back(
        {"target", 0, sc.target.center.x, sc.target.center.y, sc.target.radius, ""});
  } else {
    result.world.push_back(
        {"target_old", 0, sc.target.center.x, sc.target.center.y, sc.target.radius, ""});
    const TargetSpec& last = sc.target_changes.back().target;
    result.world.push_back({"target", 0, last.center.x, last.center.y, last.radius, ""});
  }
  for (uint32_t i = 0; i < n; ++i) {
    result.world.push_back(
        {"start", static_cast<int>(i), sc.vehicles[i].x, sc.vehicles[i].y, 0, ""});
  }
  result.world.push_back({"server", static_cast<int>(n), sc.server.x, sc.server.y, 0, ""});
  for (uint32_t i = 0; i < n; ++i) {
    result.vehicles_alive += ctl.Alive(i) ? 1 : 0;
    result.vehicles_arrived += ctl.Alive(i) && ctl.Arrived(i) ? 1 : 0;
  }
  for (size_t i = 0; i < sc.faults.size(); ++i) {
    result.faults.push_back({sc.faults[i], st.faults->Counts(i)});
  }
  result.sim_time_s = end.Seconds();
  result.events = sim.EventCount();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - st.wall0).count();
  return std::move(result);
}

}  // namespace swarmnet
