#include "swarmnet/wifi/propagation/propagation-loss.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmnet {

double WavelengthM(double frequency_hz) {
  if (!(frequency_hz > 0) || !std::isfinite(frequency_hz)) {
    throw std::invalid_argument("propagation loss: carrier frequency must be finite and > 0 Hz");
  }
  return kSpeedOfLightMps / frequency_hz;
}

PropagationLossChain::PropagationLossChain(double min_total_loss_db)
    : min_total_loss_db_(min_total_loss_db) {
  if (std::isnan(min_total_loss_db) || (std::isinf(min_total_loss_db) && min_total_loss_db > 0)) {
    throw std::invalid_argument("PropagationLossChain: floor must be a number below +infinity");
  }
}

PropagationLossChain& PropagationLossChain::Add(std::unique_ptr<PropagationLossModel> term) {
  if (!term) throw std::invalid_argument("PropagationLossChain::Add: null term");
  terms_.push_back(std::move(term));
  return *this;
}

const PropagationLossModel& PropagationLossChain::Term(size_t i) const {
  if (i >= terms_.size()) throw std::out_of_range("PropagationLossChain::Term: index out of range");
  return *terms_[i];
}

double PropagationLossChain::LossDb(const LinkEnds& link, double frequency_hz) const {
  double sum = 0;
  for (const auto& term : terms_) sum += term->LossDb(link, frequency_hz);
  return std::max(sum, min_total_loss_db_);
}

double PropagationLossChain::LossBoundDb(const LinkEnds& link, double frequency_hz,
                                         double enough_db, bool* exact) const {
  double sum = 0;
  *exact = true;
  for (const auto& term : terms_) {
    bool term_exact;
    sum += term->LossBoundDb(link, frequency_hz, enough_db - sum, &term_exact);
    *exact = *exact && term_exact;
  }
  return std::max(sum, min_total_loss_db_);
}

double PropagationLossChain::LossDb(const LinkEnds& link, double frequency_hz,
                                    double* reusable_db) const {
  double sum = 0, reusable = 0;
  for (const auto& term : terms_) {
    const double loss = term->LossDb(link, frequency_hz);
    if (term->ReusableNearby()) reusable += loss;
    sum += loss;
  }
  *reusable_db = reusable;
  return std::max(sum, min_total_loss_db_);
}

double PropagationLossChain::LossBoundDb(const LinkEnds& link, double frequency_hz,
                                         double enough_db, bool* exact, double* reusable_db) const {
  double sum = 0, reusable = 0;
  *exact = true;
  for (const auto& term : terms_) {
    bool term_exact;
    const double loss = term->LossBoundDb(link, frequency_hz, enough_db - sum, &term_exact);
    if (term->ReusableNearby()) reusable += loss;
    sum += loss;
    *exact = *exact && term_exact;
  }
  *reusable_db = reusable;
  return std::max(sum, min_total_loss_db_);
}

double PropagationLossChain::LossDbReusing(const LinkEnds& link, double frequency_hz,
                                           double reusable_db) const {
  // The reusable terms' sum enters where the first of them would: with one
  // such term (the obstruction) the additions are those LossDb makes.
  double sum = 0;
  bool added = false;
  for (const auto& term : terms_) {
    if (!term->ReusableNearby()) {
      sum += term->LossDb(link, frequency_hz);
    } else if (!added) {
      sum += reusable_db;
      added = true;
    }
  }
  return std::max(sum, min_total_loss_db_);
}

bool PropagationLossChain::HasReusableTerms() const {
  return std::any_of(terms_.begin(), terms_.end(),
                     [](const auto& term) { return term->ReusableNearby(); });
}

double PropagationLossChain::MinLossDb(const LinkBound& bound) const {
  double sum = 0;
  for (const auto& term : terms_) sum += term->MinLossDb(bound);
  return std::max(sum, min_total_loss_db_);
}

double PropagationLossChain::LossDb(const LinkEnds& link, double frequency_hz,
                                    std::vector<double>* per_term) const {
  per_term->resize(terms_.size());
  double sum = 0;
  for (size_t i = 0; i < terms_.size(); ++i) {
    (*per_term)[i] = terms_[i]->LossDb(link, frequency_hz);
    sum += (*per_term)[i];
  }
  return std::max(sum, min_total_loss_db_);
}

bool PropagationLossChain::IsCacheable() const {
  return std::all_of(terms_.begin(), terms_.end(),
                     [](const auto& term) { return term->IsCacheable(); });
}

uint64_t PropagationLossChain::StateVersion() const {
  uint64_t v = 0;
  for (const auto& term : terms_) v += term->StateVersion();
  return v;
}

}  // namespace swarmnet
