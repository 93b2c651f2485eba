// The path-loss interface every propagation model implements, and the chain
// that adds several of them up for one link.
//
// A link's loss is a sum of independent terms in dB (a distance law such as
// Friis or two-ray ground, then shadowing, then obstruction), so the channel
// holds one PropagationLossChain and never needs to know which terms it has.
// Each term says whether it may be cached per link: the wireless channel
// caches a link's loss until one end moves, which is what makes evaluating a
// model per transmission per receiver affordable.
//
// Loss is evaluated in the 2D world plane: the distance used is the horizontal
// distance |tx - rx|; antenna heights enter only where a model needs them
// (two-ray ground's ht * hr). The exception is a link with an airborne end
// (an aerial relay, docs/models/aerial-relays.md): its distance is the
// three-dimensional one between the platforms' altitudes. Ground links (both
// altitudes 0) are computed exactly as before. docs/models/propagation.md
// states every model's equations, assumptions and references.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

// Exact by the SI definition of the metre (CGPM 1983).
inline constexpr double kSpeedOfLightMps = 299792458.0;

// lambda = c / f. Throws std::invalid_argument unless f is finite and > 0:
// every model divides by it, and a zero frequency from a mis-built PHY should
// fail loudly rather than produce an infinite loss.
double WavelengthM(double frequency_hz);

// One transmitter -> receiver link.
struct LinkEnds {
  Vec2 tx;  // positions (m) in the world plane
  Vec2 rx;
  double tx_height_m = 1.5;  // antenna heights above ground (m), for two-ray ground
  double rx_height_m = 1.5;
  uint32_t tx_node = 0;  // node ids, keying per-link random draws
  uint32_t rx_node = 0;
  // Platform altitudes above ground (m): 0 for ground vehicles; > 0 for an
  // airborne node (aerial relay).
  double tx_altitude_m = 0;
  double rx_altitude_m = 0;

  bool Airborne() const { return tx_altitude_m != 0 || rx_altitude_m != 0; }
  // Horizontal distance for a ground link; for a link with an airborne end,
  // the 3D distance between the two platforms (antenna heights above the
  // platform are left out: they are metres against tens of metres of altitude).
  double DistanceM() const {
    if (!Airborne()) return Distance(tx, rx);
    const double dz = tx_altitude_m - rx_altitude_m;
    return std::sqrt(DistanceSquared(tx, rx) + dz * dz);
  }
};

// What the channel knows when bounding its reach: a distance, the carrier,
// and the tallest antenna attached.
struct LinkBound {
  double distance_m = 0;
  double frequency_hz = 0;
  double max_height_m = 1.5;
};

class PropagationLossModel {
 public:
  virtual ~PropagationLossModel() = default;

  // A lower bound on LossDb over every link of this length (any positions,
  // any antenna heights up to max_height_m, any random draw the model may
  // make, up to 6 sigma for Gaussian terms). The channel uses it to find how
  // far a transmission can reach the delivery floor. The default, 0 dB, is
  // right for terms that only add loss (obstruction); distance laws and terms
  // that can reduce loss must override it.
  virtual double MinLossDb(const LinkBound&) const { return 0.0; }

  // Attenuation in dB for this link at this carrier frequency: positive means
  // the received power is lower. Distance laws never return a negative value;
  // a zero-mean shadowing term may. Must be fast and must not allocate: it runs
  // per transmission per receiver whenever the cache misses.
  virtual double LossDb(const LinkEnds& link, double frequency_hz) const = 0;

  // For a caller that needs the loss only if it is below `enough_db` (the
  // channel: a link whose loss exceeds its budget is below the delivery
  // floor and dropped): either the exact LossDb (*exact = true) or, with
  // *exact = false, a lower bound of LossDb that a model found cheaper than
  // the loss, meant to be at least `enough_db` (the caller decides with it
  // and computes LossDb when it does not suffice). The default computes
  // LossDb. Only called for cacheable models (a bound must not consume
  // random draws the exact evaluation would then repeat).
  virtual double LossBoundDb(const LinkEnds& link, double frequency_hz, double enough_db,
                             bool* exact) const {
    (void)enough_db;
    *exact = true;
    return LossDb(link, frequency_hz);
  }

  // True for a term whose loss changes only when an end moves by a good part
  // of the link's first Fresnel-zone radius (obstruction by the obstacles),
  // unlike a distance law, which changes with every step. A channel set to
  // reuse such terms (WirelessChannelConfig::obstruction_reuse_m > 0, an
  // approximation, off by default) keeps their sum while both ends stay
  // within that distance of where it was computed and re-evaluates only the
  // other terms (docs/models/propagation.md, "Reusing the obstruction loss").
  virtual bool ReusableNearby() const { return false; }

  // False when the loss can change while both ends stay put (a fresh random
  // draw per packet): the channel must then evaluate it on every packet.
  virtual bool IsCacheable() const { return true; }
  // For a cacheable model whose loss depends on more than the two ends (the
  // obstacles): a number that changes whenever that state does. Losses cached
  // at another version are stale. Models that depend on the ends alone keep 0.
  virtual uint64_t StateVersion() const { return 0; }

  // Short lower-case name for the `swarmnet link` diagnostic table.
  virtual const char* Name() const = 0;
};

// The sum of its terms, evaluated in the order they were added. The chain owns
// the terms and is itself a model, so chains nest.
//
// The total is floored at `min_total_loss_db` (default 0 dB): a passive channel
// cannot deliver more power than was sent, and a negative shadowing draw on a
// very short link would otherwise claim it does. Pass
// -std::numeric_limits<double>::infinity() to get the raw sum.
class PropagationLossChain final : public PropagationLossModel {
 public:
  explicit PropagationLossChain(double min_total_loss_db = 0);

  // Appends a term; throws std::invalid_argument for a null pointer.
  PropagationLossChain& Add(std::unique_ptr<PropagationLossModel> term);
  // Constructs a term in place and returns it (for reading its options back).
  template <class Model, class... Args>
  Model& Emplace(Args&&... args) {
    auto term = std::make_unique<Model>(std::forward<Args>(args)...);
    Model& ref = *term;
    Add(std::move(term));
    return ref;
  }

  size_t Size() const { return terms_.size(); }
  bool Empty() const { return terms_.empty(); }
  // Throws std::out_of_range when i >= Size().
  const PropagationLossModel& Term(size_t i) const;
  double MinTotalLossDb() const { return min_total_loss_db_; }

  double LossDb(const LinkEnds& link, double frequency_hz) const override;
  double MinLossDb(const LinkBound& bound) const override;
  // The terms in order, each asked for a bound against what is left of
  // `enough_db` after the terms before it; exact when every term was. The
  // sum is formed as in LossDb, so a bound is never above the exact total.
  double LossBoundDb(const LinkEnds& link, double frequency_hz, double enough_db,
                     bool* exact) const override;
  // LossDb, and the sum of its ReusableNearby() terms into *reusable_db
  // (0 when there are none).
  double LossDb(const LinkEnds& link, double frequency_hz, double* reusable_db) const;
  // LossBoundDb, and the same sum of the ReusableNearby() terms' parts of
  // it into *reusable_db (a bound of theirs when *exact is false).
  double LossBoundDb(const LinkEnds& link, double frequency_hz, double enough_db, bool* exact,
                     double* reusable_db) const;
  // LossDb with the ReusableNearby() terms' sum taken as `reusable_db` (from
  // the call above at nearby positions) instead of evaluated: the other
  // terms are evaluated for `link`, added in the same order, and floored.
  double LossDbReusing(const LinkEnds& link, double frequency_hz, double reusable_db) const;
  // True when some term is ReusableNearby().
  bool HasReusableTerms() const;
  // As above, and writes term i's own loss into (*per_term)[i] (resized to
  // Size(); reuses its capacity, so a diagnostic loop allocates once). The
  // total differs from the sum of the breakdown only when the floor applies.
  double LossDb(const LinkEnds& link, double frequency_hz, std::vector<double>* per_term) const;

  // True when every term is cacheable (an empty chain is).
  bool IsCacheable() const override;
  // The sum of the terms' versions: each only grows, so the sum changes
  // whenever one does.
  uint64_t StateVersion() const override;
  const char* Name() const override { return "chain"; }

 private:
  std::vector<std::unique_ptr<PropagationLossModel>> terms_;
  double min_total_loss_db_;
};

}  // namespace swarmnet
