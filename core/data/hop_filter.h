#ifndef GYROCOMP_CORE_DATA_HOP_FILTER_H_
#define GYROCOMP_CORE_DATA_HOP_FILTER_H_

#include <limits>

namespace gyrocomp {

// Longitudinal-mode hops in the normalised intensity, tracked with O(1)
// state (docs/METHOD.md#mode-hops).
//
// When the path-length control runs out of range the gyro locks to a
// neighbouring mode: the intensity steps within one sample and then stays
// put, and the bias/intensity relation of the new mode differs from the old
// one (SEED-METHOD "mode hopping"). A fast discharge change also moves the
// intensity a lot in one sample, but keeps moving in the next ones (a lag),
// and a handling glitch comes straight back. So a step d_t = Ī_t - Ī_{t-1}
// of sample t >= 2 is
//   a candidate  when |d_t| >= jump_threshold and the intensity was settled
//                before it, |d_{t-1}| < settle_ratio * |d_t| (which also
//                keeps the return of a glitch from counting), and
//   a hop        when, in addition, |d_{t+1}| < settle_ratio * |d_t|.
// The hop state h_t is the sum of the hop steps so far and the de-hopped
// intensity is u_t = Ī_t - h_t: hops leave no rate in u, and h says which
// mode the gyro is in relative to the one the record started in.
//
// A candidate is decided one sample late, so its features are emitted with
// the next sample's (before them); every other sample's features are
// emitted with the sample itself. A candidate that is the last sample of a
// record is never emitted.
struct HopRule {
  // The default never fires: no hop tracking, u = Ī.
  double jump_threshold = std::numeric_limits<double>::infinity();
  double settle_ratio = 0.3;
  bool enabled() const { return jump_threshold < std::numeric_limits<double>::infinity(); }
};

// Features of one sample t >= 2 with its hop decided:
// [u_t, Δu_t, Δ²u_t] and the hop state h_t.
struct HopSample {
  long index = 0;  // t, counted from the record's first sample
  double u = 0.0;
  double du = 0.0;   // u_t - u_{t-1}
  double d2u = 0.0;  // (u_t - u_{t-1}) - (u_{t-1} - u_{t-2})
  double h = 0.0;
};

// Thread safety: one instance per record stream.
class HopFilter {
 public:
  explicit HopFilter(const HopRule& rule = {}) : rule_(rule) {}

  // Forgets the record; the next Push is sample 0.
  void Reset();

  // Feeds normalised intensity Ī_t and writes the samples whose features
  // became final, oldest first, to out[0..return value). At most 2. With
  // the default rule, sample t >= 2 is emitted at t with u = Ī and
  // features bit-identical to MakeFeatures().
  int Push(double intensity, HopSample out[2]);

  long samples() const { return index_; }
  // The last sample pushed is an undecided candidate: the next Push may
  // emit 2 samples (otherwise at most 1).
  bool pending() const { return pending_; }
  double hop_state() const { return h_; }

 private:
  // Emits sample index_t at de-hopped intensity u (updating prev_u_/prev_du_).
  HopSample Emit(long t, double u);

  HopRule rule_;
  long index_ = 0;
  double prev_i_ = 0.0;   // Ī_{t-1}
  double prev_d_ = 0.0;   // d_{t-1}
  double prev_u_ = 0.0;   // u of the last decided sample
  double prev_du_ = 0.0;  // Δu of the last decided sample
  double h_ = 0.0;
  bool pending_ = false;  // sample t-1 is an undecided candidate
  double pending_step_ = 0.0;
  double pending_i_ = 0.0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_HOP_FILTER_H_
