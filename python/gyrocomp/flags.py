"""Per-sample flags of a compensated batch (core/live/sample_flags.h)."""

import enum


class SampleFlag(enum.IntFlag):
    """What the server's live path did to one sample (CompensatedBatch.flags).

    Bits not listed here may be added; treat unknown bits as "do not trust
    without looking".
    """

    WARM_UP = 1 << 0  # record start: the features are not complete yet
    INTENSITY_HELD = 1 << 1  # a suspect intensity sample is held: the answer lags
    GLITCH_BRIDGED = 1 << 2  # a held glitch was bridged on the straight line here
    EVENT_ACCEPTED = 1 << 3  # a held run was accepted as a real change here
    STUCK = 1 << 4  # the intensity monitor repeats its value
    STUCK_BRIDGED = 1 << 5  # a stuck run was bridged here
    GAP_BRIDGED = 1 << 6  # a gap in t_s was bridged before this sample
    GAP_RESET = 1 << 7  # a gap over the limit before this sample: state restarted
    INTENSITY_OUT_OF_RANGE = 1 << 8  # intensity outside the training range: extrapolating
    MODE_UNTRACKED = 1 << 9  # a laser mode no training record reached
