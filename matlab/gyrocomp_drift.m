function out = gyrocomp_drift(model, live, bias_hz)
% GYROCOMP_DRIFT  gyrocomp's live compensation, reproduced from a model's weights.
%
%   S = load('applied.mat');      % gyrocomp apply --format mat --out applied.mat
%   out = gyrocomp_drift(S.model, S.live, S.series.bias_hz);
%   max(abs(out.compensated_bias_hz - S.series.compensated_bias_hz))
%
% model    the `model` struct of a gyrocomp .mat file (`gyrocomp apply
%          --format mat`, or `gyrocomp models export --format mat`)
% live     the `live` struct of `gyrocomp apply --format mat`: the intensity
%          values the live path fed the model (after its glitch and stuck
%          guard and its gap bridging, which this script does not redo),
%          how many of them each raw sample's answer used, and where the
%          features restarted after a long gap
% bias_hz  the measured bias, n x 1, Hz (series.bias_hz)
%
% out.predicted_drift_hz, out.compensated_bias_hz, out.drift_sigma_hz
% (n x 1, Hz; drift_sigma_hz zero for a model without confidence).
%
% What it computes (docs/MATLAB.md, docs/METHOD.md), from the weights:
%   1. normalise: I = (v - intensity_min_v) / (intensity_max_v - intensity_min_v);
%   2. mode-hop tracking (core/data/hop_filter.h): a step d_t = I_t - I_{t-1}
%      (t >= 2) with |d_t| >= jump_threshold after a settled sample,
%      |d_{t-1}| < settle_ratio |d_t|, is a candidate, decided one sample
%      late: a hop when |d_{t+1}| < settle_ratio |d_t|; the hop state h sums
%      the hops and u = I - h; features x_t = [u_t; du_t; d2u_t] of every
%      sample t >= 2 (with hops off u = I);
%   3. members: f_k(x) = tanh layers then a linear output; an anchored
%      member's step is f_k(x) - f_k([u; 0; 0]); the step is the mean over
%      members plus the change of the mode level offset(m) + slope(m) u of
%      the mode m the hop state is in;
%   4. the drift is span times the running sum of the steps, span =
%      bias_max_hz - bias_min_hz; the confidence is confidence_scale times
%      the sample std over members of their own drift sums;
%   5. raw sample j answers with the drift after the first
%      live.decided_through(j) decided values: compensated = bias - drift.
% Runs in MATLAB and GNU Octave; no toolbox.

  nrm = model.normaliser;
  span = nrm.bias_max_hz - nrm.bias_min_hz;
  ibar = (live.decided_intensity_v(:) - nrm.intensity_min_v) / ...
         (nrm.intensity_max_v - nrm.intensity_min_v);
  [X, H, at, segment] = hop_features(model.hops, ibar, live.feature_restarts(:));

  % Members' steps, one row per member, one column per emitted sample.
  members = model.members;
  M = numel(members);
  E = size(X, 2);
  steps = zeros(M, E);
  still = [X(1, :); zeros(2, E)];
  for k = 1:M
    steps(k, :) = forward(members(k), X);
    if model.anchored
      steps(k, :) = steps(k, :) - forward(members(k), still);
    end
  end
  mean_step = sum(steps, 1) / M;

  % Mode levels (Model::ModeLevel); a restart starts at level 0.
  level = zeros(1, E);
  for e = 1:E
    m = mode_of(model.hops, H(e));
    if m > 0
      level(e) = model.mode_offset(m) + model.mode_slope(m) * X(1, e);
    end
  end
  previous = [0, level(1:end - 1)];
  previous([true, segment(2:end) ~= segment(1:end - 1)]) = 0;
  drift_e = cumsum(span * (mean_step + (level - previous)));

  % Spread of the members' own drifts (confidence).
  has_confidence = model.confidence_scale > 0 && M >= 2;
  if has_confidence
    spread_e = std(cumsum(span * steps, 2), 0, 1);
  else
    spread_e = zeros(1, E);
  end

  % Emissions after the first q decided values, then per raw sample.
  K = numel(ibar);
  emitted_by = [0; cumsum(accumarray(at(:), 1, [K, 1]))];
  used = emitted_by(live.decided_through(:) + 1);
  drift_ext = [0, drift_e];
  spread_ext = [0, spread_e];
  out.predicted_drift_hz = drift_ext(used + 1).';
  out.compensated_bias_hz = bias_hz(:) - out.predicted_drift_hz;
  out.drift_sigma_hz = has_confidence * model.confidence_scale * spread_ext(used + 1).';
end

function y = forward(member, x)
  % Fully-connected network: tanh on every layer but the last (linear).
  W = member.W;
  b = member.b;
  a = x;
  L = numel(W);
  for l = 1:L
    a = W{l} * a + b{l}(:);
    if l < L
      a = tanh(a);
    end
  end
  y = a(1, :);
end

function m = mode_of(hops, h)
  % HopModes::ModeOf: the nearest level within tolerance (1-based), or 0.
  m = 0;
  best = hops.tolerance;
  levels = hops.levels(:);
  for j = 1:numel(levels)
    distance = abs(h - levels(j));
    if distance <= best
      m = j;
      best = distance;
    end
  end
end

function [X, H, at, segment] = hop_features(hops, ibar, restarts)
  % HopFilter::Push over the decided values: X (3 x E features), H (hop
  % state), at (the decided value whose push emitted it), segment (count of
  % feature restarts before it).
  threshold = hops.jump_threshold;
  if ~hops.enabled
    threshold = Inf;
  end
  ratio = hops.settle_ratio;
  K = numel(ibar);
  X = zeros(3, K);
  H = zeros(1, K);
  at = zeros(1, K);
  segment = zeros(1, K);
  E = 0;
  t = 0;
  seg = 0;
  for q = 1:K
    if any(restarts == q - 1) && q > 1
      t = 0;
      seg = seg + 1;
    end
    x = ibar(q);
    if t == 0
      prev_i = x; prev_u = x; prev_du = 0; prev_d = 0; h = 0; pending = false;
    else
      d = x - prev_i;
      before = prev_d;
      prev_i = x;
      prev_d = d;
      if pending
        pending = false;
        if abs(d) < ratio * abs(pending_step)
          h = h + pending_step;
        end
        u = pending_i - h;
        E = E + 1;
        X(:, E) = [u; u - prev_u; (u - prev_u) - prev_du];
        H(E) = h; at(E) = q; segment(E) = seg;
        prev_du = u - prev_u;
        prev_u = u;
      end
      if t >= 2 && abs(d) >= threshold && abs(before) < ratio * abs(d)
        pending = true;
        pending_step = d;
        pending_i = x;
      else
        u = x - h;
        if t >= 2  % sample 1 only updates the state: it has no second difference
          E = E + 1;
          X(:, E) = [u; u - prev_u; (u - prev_u) - prev_du];
          H(E) = h; at(E) = q; segment(E) = seg;
        end
        prev_du = u - prev_u;
        prev_u = u;
      end
    end
    t = t + 1;
  end
  X = X(:, 1:E);
  H = H(1:E);
  at = at(1:E);
  segment = segment(1:E);

end
