#ifndef GYROCOMP_CORE_DATA_SAMPLE_CHANNELS_H_
#define GYROCOMP_CORE_DATA_SAMPLE_CHANNELS_H_

namespace gyrocomp {

// The five sample channels a Record shares with the column-wise batch types
// (the client's SampleBatch, core/live BatchView): to.<channel> =
// fn(from.<channel>) for t_s, bias_hz, intensity_v, temperature_c and
// current_ma, in that order. The one list of the channels for code that
// moves samples between those types.
template <typename From, typename To, typename Fn>
void MapSampleChannels(const From& from, To& to, Fn&& fn) {
  to.t_s = fn(from.t_s);
  to.bias_hz = fn(from.bias_hz);
  to.intensity_v = fn(from.intensity_v);
  to.temperature_c = fn(from.temperature_c);
  to.current_ma = fn(from.current_ma);
}

// to.<channel> = from.<channel> for the five channels (MapSampleChannels).
template <typename From, typename To>
void CopySampleChannels(const From& from, To& to) {
  MapSampleChannels(
      from, to, [](const auto& channel) -> const auto& { return channel; });
}

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_SAMPLE_CHANNELS_H_
