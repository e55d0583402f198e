#include "core/live/spike_guard.h"

#include <algorithm>
#include <cmath>

namespace gyrocomp {

SpikeGuard::SpikeGuard(const SpikeGuardOptions& options) : options_(options) {}

int SpikeGuard::max_emit() const { return std::max(options_.max_hold, options_.max_stuck) + 1; }

void SpikeGuard::Reset() { *this = SpikeGuard(options_); }

double SpikeGuard::Threshold() const {
  return options_.threshold * std::max(scale_, options_.min_scale);
}

void SpikeGuard::Accept(double x, bool learn_scale) {
  // count_ already counts x; the first value only sets the state.
  if (count_ == 1) {
    x1_ = x;
    return;
  }
  const double d = x - x1_;
  const double e = x - (x1_ + slope_);  // innovation
  if (learn_scale) {
    // Plain mean over the warm-up, EWMA after it.
    const double w =
        count_ <= options_.warm_up ? 1.0 / static_cast<double>(count_ - 1) : options_.scale_alpha;
    scale_ += w * (std::fabs(e) - scale_);
  }
  slope_ += options_.slope_alpha * (d - slope_);
  last_d_ = d;
  x1_ = x;
}

bool SpikeGuard::OnRamp(double x) const {
  // x continues the line through the last accepted value and the held one:
  // a fast but smooth change (a discharge-current transient), not a spike.
  const double jump = held_values_[0] - x1_;
  return std::fabs(x - (held_values_[0] + jump)) <= options_.ramp_fraction * std::fabs(jump);
}

void SpikeGuard::BridgeTo(double x, double* out) {
  // v_k = x_a + (k + 1) / (held + 1) * (x - x_a),  k = 0 .. held-1,
  // x_a the last accepted value.
  const double base = x1_;
  const double steps = static_cast<double>(held_ + 1);
  for (int k = 0; k < held_; ++k) {
    out[k] = base + static_cast<double>(k + 1) / steps * (x - base);
    Accept(out[k], false);
  }
}

int SpikeGuard::Push(double x, double* out, Decision* decision) {
  ++count_;
  *decision = Decision::kNone;
  if (count_ <= options_.warm_up) {
    Accept(x, true);
    out[0] = x;
    return 1;
  }
  if (mode_ == Mode::kStuckLong) {
    if (x == x1_) {
      Accept(x, false);
      out[0] = x;
      *decision = Decision::kStuck;
      return 1;
    }
    mode_ = Mode::kNormal;
  }
  switch (mode_) {
    case Mode::kNormal: {
      if (options_.bridge_stuck && x == x1_) {
        mode_ = Mode::kStuck;
        held_ = 1;
        *decision = Decision::kStuckHeld;
        return 0;
      }
      if (std::fabs(x - (x1_ + slope_)) > Threshold()) {
        mode_ = Mode::kSuspect;
        held_values_[0] = x;
        held_ = 1;
        *decision = Decision::kHeld;
        return 0;
      }
      Accept(x, true);
      out[0] = x;
      return 1;
    }
    case Mode::kSuspect: {
      const double predicted = x1_ + static_cast<double>(held_ + 1) * slope_;
      const int n = held_ + 1;
      // The prediction's error grows with its reach: the band widens with
      // the run.
      if (std::fabs(x - predicted) <= static_cast<double>(n) * Threshold()) {
        // A glitch: the held run becomes the straight line to x.
        BridgeTo(x, out);
        glitch_samples_ += held_;
        Accept(x, true);
        out[held_] = x;
        *decision = Decision::kGlitch;
      } else if (held_ < options_.max_hold && !(held_ == 1 && OnRamp(x))) {
        held_values_[static_cast<std::size_t>(held_++)] = x;
        *decision = Decision::kHeld;
        return 0;
      } else {
        // A real change: replay it as measured.
        for (int k = 0; k < held_; ++k) {
          out[k] = held_values_[static_cast<std::size_t>(k)];
          Accept(out[k], false);
        }
        const double previous_d = last_d_;
        Accept(x, false);
        out[held_] = x;
        slope_ = last_d_;
        scale_ = std::max(scale_, 2.0 * std::fabs(last_d_ - previous_d) / options_.threshold);
        *decision = Decision::kEvent;
      }
      mode_ = Mode::kNormal;
      held_ = 0;
      return n;
    }
    case Mode::kStuck: {
      if (x == x1_) {
        if (held_ < options_.max_stuck) {
          ++held_;
          *decision = Decision::kStuckHeld;
          return 0;
        }
        // Too long to bridge: pass the run on as measured.
        const int n = held_ + 1;
        for (int k = 0; k < n; ++k) {
          out[k] = x;
          Accept(x, false);
        }
        mode_ = Mode::kStuckLong;
        held_ = 0;
        *decision = Decision::kStuck;
        return n;
      }
      const double base = x1_;
      const int n = held_ + 1;
      BridgeTo(x, out);
      stuck_samples_ += held_;
      Accept(x, false);
      out[held_] = x;
      slope_ = (x - base) / static_cast<double>(n);
      mode_ = Mode::kNormal;
      held_ = 0;
      *decision = Decision::kStuckBridged;
      return n;
    }
    case Mode::kStuckLong:
      break;
  }
  return 0;  // not reached
}

int SpikeGuard::Flush(double* out) {
  int n = 0;
  if (mode_ == Mode::kSuspect) {
    for (; n < held_; ++n) {
      out[n] = held_values_[static_cast<std::size_t>(n)];
      Accept(out[n], false);
    }
  } else if (mode_ == Mode::kStuck) {
    const double x = x1_;
    for (; n < held_; ++n) {
      out[n] = x;
      Accept(x, false);
    }
  }
  if (mode_ != Mode::kStuckLong) mode_ = Mode::kNormal;
  held_ = 0;
  return n;
}

void SpikeGuard::AcceptAfterGap(double x, long missing) {
  // What came before the gap says little about the slope after it: the
  // guard learns afresh (warm-up) from x on.
  count_ = 1;
  const double d = (x - x1_) / static_cast<double>(missing + 1);
  slope_ = d;
  last_d_ = d;
  x1_ = x;
  mode_ = Mode::kNormal;
}

}  // namespace gyrocomp
